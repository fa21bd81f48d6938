#!/usr/bin/env bash
# Builds the committed WebAssembly package pkg/ (ES module for the web and for
# documentation pages). wasm-opt is off (Cargo.toml metadata): its download is not
# reachable here. The copy of the README that wasm-pack adds is removed.
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build --target web --release --out-dir pkg
rm -f pkg/.gitignore pkg/README.md
