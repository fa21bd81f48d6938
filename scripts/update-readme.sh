#!/usr/bin/env bash
# Regenerates the README's parameter table from the schema (`bemrom parameters`, between
# the <!-- parameters:begin --> and <!-- parameters:end --> markers), the validation table
# of docs/validation.md from `bemrom validate` (between <!-- validation:begin --> and
# <!-- validation:end -->), the default case's SVG graphs and gust, and the page's
# screenshot (docs/screenshot.png, from the e2e test).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-target}/release/bemrom"
# between FILE NAME TABLE: replaces the lines between FILE's NAME markers by TABLE's.
between() {
  awk -v table="$3" -v name="$2" '
    $0 == "<!-- " name ":begin -->" { print; while ((getline line < table) > 0) print line; skip = 1; next }
    $0 == "<!-- " name ":end -->" { skip = 0 }
    !skip { print }
  ' "$1" > "$1.new"
  mv "$1.new" "$1"
}
table=$(mktemp)
"$bin" parameters > "$table"
between README.md parameters "$table"
"$bin" validate --format markdown > "$table"
between docs/validation.md validation "$table"
rm -f "$table"
"$bin" flutter --svg docs/flutter-default.svg > /dev/null
"$bin" mesh --aspect-ratio 1 --body-diameter-ratio 0.4 --svg docs/wing-body-mesh.svg > /dev/null
"$bin" gust --svg docs/gust.svg > /dev/null
# The e2e test saves its screenshot of the default case to target/e2e/.
node tests/e2e/page.test.mjs "$bin"
cp target/e2e/screenshot.png docs/screenshot.png
cp target/e2e/mode.png docs/mode.png
echo "README.md parameter table, docs/validation.md table, docs/flutter-default.svg, docs/wing-body-mesh.svg, docs/gust.svg, docs/screenshot.png and docs/mode.png updated"
