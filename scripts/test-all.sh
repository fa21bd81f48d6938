#!/usr/bin/env bash
# Runs every test of bemrom: formatting, the native tests (release: dense linear algebra
# is slow unoptimised) and the wasm32 build of the library.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --check
cargo test --release --all-targets
cargo build --release --lib --target wasm32-unknown-unknown
echo "all tests passed"
