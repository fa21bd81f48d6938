#!/usr/bin/env bash
# Regenerates the validation table in README.md from `bemrom validate` (between the
# <!-- validation:begin --> and <!-- validation:end --> markers).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
table=$(mktemp)
./target/release/bemrom validate --format markdown > "$table"
awk -v table="$table" '
  /<!-- validation:begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- validation:end -->/ { skip = 0 }
  !skip { print }
' README.md > README.md.new
mv README.md.new README.md
rm -f "$table"
./target/release/bemrom flutter --svg docs/flutter-default.svg > /dev/null
./target/release/bemrom mesh --aspect-ratio 1 --body-diameter-ratio 0.4 --svg docs/wing-body-mesh.svg > /dev/null
echo "README.md validation table, docs/flutter-default.svg and docs/wing-body-mesh.svg updated"
