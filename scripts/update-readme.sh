#!/usr/bin/env bash
# Regenerates the validation table in README.md from `bemrom validate` (between the
# <!-- validation:begin --> and <!-- validation:end --> markers), the default case's SVG
# graphs, and the page's screenshot (docs/screenshot.png, from the e2e test).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-target}/release/bemrom"
table=$(mktemp)
"$bin" validate --format markdown > "$table"
awk -v table="$table" '
  /<!-- validation:begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- validation:end -->/ { skip = 0 }
  !skip { print }
' README.md > README.md.new
mv README.md.new README.md
rm -f "$table"
"$bin" flutter --svg docs/flutter-default.svg > /dev/null
"$bin" mesh --aspect-ratio 1 --body-diameter-ratio 0.4 --svg docs/wing-body-mesh.svg > /dev/null
# The e2e test saves its screenshot of the default case to target/e2e/.
node tests/e2e/page.test.mjs "$bin"
cp target/e2e/screenshot.png docs/screenshot.png
echo "README.md validation table, docs/flutter-default.svg, docs/wing-body-mesh.svg and docs/screenshot.png updated"
