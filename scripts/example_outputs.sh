#!/usr/bin/env bash
# Writes what lpg-cli makes of every bundled example into OUT_DIR: the time-series CSV (default
# and German format), the summary as JSON and CSV, the printed report, the canonical plan; and
# every preset scaled to 30 t. Run it with two builds and `diff -r` the folders to see
# whether a change moved any number (the refactoring check of issue 13).
# Usage: scripts/example_outputs.sh LPG_CLI OUT_DIR
set -euo pipefail
cli=$(realpath "$1")
out=$2
mkdir -p "$out"
cd "$out" # relative names: the printed reports do not depend on where OUT_DIR is
for ex in $("$cli" examples | awk 'NF {print $1}'); do
  "$cli" run "$ex" --csv "$ex.csv" --summary "$ex.summary.json" > "$ex.report.txt" 2>&1 || true
  "$cli" run "$ex" --summary "$ex.summary.csv" -q > /dev/null 2>&1 || true
  "$cli" run "$ex" --repeat 3 --locale de --csv "$ex.x3.de.csv" -q > /dev/null 2>&1 || true
  "$cli" format "$ex" -o "$ex.format.lpg.json" > /dev/null 2>&1 || true
done
for p in $("$cli" presets | awk 'NF {print $1}'); do
  "$cli" scale "$p" --mass 30000 -o "$p.scaled.json" > /dev/null 2>&1 || true
done
ls | wc -l
