#!/usr/bin/env bash
# sew-batch: one folder per pattern with report and series, a summary in CSV and Markdown, a non-zero
# exit when one pattern fails, and the other patterns still sewn.
set -uo pipefail
cli=$1
root="$(cd "$(dirname "$0")/../.." && pwd)"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail=0
"$cli" sew-batch "$root/patterns/rectangle_pair.json" "$root/tests/data/invalid/open_loop.json" \
  --out "$out" --edge-length 40 --max-frames 30 >"$out/stdout" 2>"$out/stderr"
code=$?
[ "$code" -eq 1 ] || { echo "FAIL: exit $code with a failing pattern (expected 1)"; fail=1; }
for f in rectangle_pair/report.json rectangle_pair/series.csv rectangle_pair/garment.glb summary.csv summary.md; do
  [ -s "$out/$f" ] || { echo "FAIL: $f missing"; fail=1; }
done
grep -q '^rectangle_pair,[0-9]*,\(settled\|frame_limit\),' "$out/summary.csv" || { echo "FAIL: good pattern row"; cat "$out/summary.csv"; fail=1; }
grep -q '^open_loop,,failed,' "$out/summary.csv" || { echo "FAIL: failed pattern row"; fail=1; }
grep -q "open loop" "$out/open_loop/sew.log" || { echo "FAIL: the failure's reason is not in its log"; fail=1; }
[ "$(wc -l < "$out/rectangle_pair/series.csv")" -eq 31 ] || { echo "FAIL: series rows"; fail=1; }
"$cli" sew-batch 2>/dev/null; [ $? -eq 2 ] || { echo "FAIL: no pattern is not a usage error"; fail=1; }
exit $fail
