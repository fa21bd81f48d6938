#!/usr/bin/env bash
# Runs every test of bemrom: formatting, the native tests (release: dense linear algebra
# is slow unoptimised), the wasm32 build of the library and the binding's tests under
# Node (`wasm-pack test --node`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --check
cargo test --release --all-targets
cargo build --release --lib --target wasm32-unknown-unknown
wasm-pack test --node --release -- --test wasm
echo "all tests passed"
