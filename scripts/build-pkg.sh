#!/usr/bin/env bash
# Builds the committed WebAssembly package pkg/ (an npm package: ES module for the web,
# bundlers and Node, and the <bemrom-flutter> element). Everything in pkg/ is generated:
# wasm-pack's output (wasm-pack's own wasm-opt download is not reachable here, so it is
# off in Cargo.toml's metadata), then wasm-opt from npm's binaryen (tools/, installed by
# scripts/setup.sh; deterministic, so the package rebuilds byte for byte), the element's
# files and the package's README copied from npm/, and package.json completed by
# npm/package.mjs; pkg/schema.json by npm/schema.mjs. BEMROM_WASM_OPT=0 skips wasm-opt (for measuring it).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build --target web --release --out-dir pkg
rm -f pkg/.gitignore pkg/README.md
if [ "${BEMROM_WASM_OPT:-1}" != 0 ]; then
  opt=tools/node_modules/.bin/wasm-opt
  if [ ! -x "$opt" ]; then
    echo "build-pkg: no $opt (bash scripts/setup.sh installs it)" >&2
    exit 1
  fi
  "$opt" -O3 pkg/bemrom_bg.wasm -o pkg/bemrom_bg.wasm
fi
cp npm/element.js npm/element-worker.js npm/plain-error.js npm/element.d.ts npm/README.md pkg/
# configSchema() and defaultConfig() as JSON: the page builds its form from it while the
# wasm compiles (and a documentation tool can read the parameter table without it).
node npm/schema.mjs pkg/schema.json
node npm/package.mjs pkg/package.json
