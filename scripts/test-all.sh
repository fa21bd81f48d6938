#!/usr/bin/env bash
# Runs every test of bemrom: formatting, the native tests (release: dense linear algebra
# is slow unoptimised), the wasm32 build of the library and the binding's tests under
# Node (`wasm-pack test --node`), the committed pkg/, the npm package as installed from
# its tarball (tests/e2e/package.test.mjs), and the pages end to end in headless Chromium
# (tests/e2e/page.test.mjs, flap.test.mjs, tables.test.mjs, si-tables.test.mjs,
# embed.test.mjs, study.test.mjs and gust.test.mjs against `bemrom serve`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# tests/export.rs runs the exported Python file with numpy from setup.sh's venv.
export PYTHON="$PWD/tools/venv/bin/python3"
cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
cargo test --release --all-targets
cargo build --release --lib --target wasm32-unknown-unknown
wasm-pack test --node --release -- --test wasm
# The committed pkg/ must be what the sources build.
bash scripts/build-pkg.sh
# (`git rev-parse`, not `-d .git`: in a worktree .git is a file.)
if git rev-parse --git-dir >/dev/null 2>&1 && [ -n "$(git status --porcelain -- pkg)" ]; then
  git status --short -- pkg
  echo "pkg/ is stale: run bash scripts/build-pkg.sh and commit it" >&2
  exit 1
fi
# No installed packages in the repository: a committed node_modules (a worktree's link)
# pointed at itself in a fresh clone.
if git rev-parse --git-dir >/dev/null 2>&1 && git ls-files | grep -qE '(^|/)node_modules(/|$)'; then
  git ls-files | grep -E '(^|/)node_modules(/|$)'
  echo "node_modules is tracked: git rm --cached it" >&2
  exit 1
fi
# The page end to end, served by the release binary (built by the tests above).
cargo build --release --bin bemrom
bin="${CARGO_TARGET_DIR:-target}/release/bemrom"
# The package: npm pack, installed offline into an empty folder, run in Node and in a page.
node tests/e2e/package.test.mjs "$bin"
node tests/e2e/page.test.mjs "$bin"
node tests/e2e/flap.test.mjs "$bin"
node tests/e2e/tables.test.mjs "$bin"
node tests/e2e/si-tables.test.mjs "$bin"
node tests/e2e/embed.test.mjs "$bin"
node tests/e2e/study.test.mjs "$bin"
node tests/e2e/gust.test.mjs "$bin"
echo "all tests passed"
