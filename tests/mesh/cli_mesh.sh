#!/usr/bin/env bash
# seamster-cli mesh end to end: the report's fields and equal seam counts for every example and every
# subdivision scheme, exports written, and the exit codes for bad input (1) and bad usage (2).
set -u
cli="$1"; patterns="$2"; invalid="$3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() {  # check REPORT: fields present, equal counts, Q >= 0.9 unless subdivided 1to6
  python3 - "$1" "$2" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); min_q = float(sys.argv[2])
for p in r["panels"]:
    for k in ("name", "vertices", "triangles", "quality_mean", "quality_min", "min_angle_deg"): assert k in p, k
    assert p["quality_mean"] >= min_q, (sys.argv[1], p)
for s in r["seams"]:
    for k in ("name", "kind", "length_a_mm", "length_b_mm", "mismatch_pct", "vertices_a", "vertices_b"): assert k in s, k
    assert s["vertices_a"] == s["vertices_b"] >= 2, (sys.argv[1], s)
t = r["totals"]
assert t["vertices"] == sum(p["vertices"] for p in r["panels"])
assert t["seam_pairs"] == sum(s["vertices_a"] for s in r["seams"])
PY
}
for f in "$patterns"/*.json; do
  name=$(basename "$f" .json)
  "$cli" mesh "$f" --report "$work/$name.json" --out "$work/$name.glb" >/dev/null || { echo "mesh $name failed"; fail=1; }
  check "$work/$name.json" 0.9
  [ -s "$work/$name.glb" ] || { echo "no glb for $name"; fail=1; }
  for s in 1to4 1to3 1to6; do
    "$cli" mesh "$f" --edge-length 20 --subdivide "$s" --smooth 3 --report "$work/$name.$s.json" >/dev/null || fail=1
    check "$work/$name.$s.json" 0.8
  done
done
"$cli" mesh "$patterns/rectangle_pair.json" --edge-length -1 >/dev/null 2>&1; [ $? -eq 1 ] || { echo "negative edge length should exit 1"; fail=1; }
"$cli" mesh "$patterns/rectangle_pair.json" --subdivide 2to9 >/dev/null 2>&1; [ $? -eq 2 ] || { echo "bad scheme should exit 2"; fail=1; }
"$cli" mesh "$invalid/self_intersecting.json" >/dev/null 2>"$work/err"; [ $? -eq 1 ] || { echo "invalid file should exit 1"; fail=1; }
grep -q "^error: .*/panels/0" "$work/err" || { echo "no located error for the self-intersecting outline"; fail=1; }
"$cli" mesh "$patterns/rectangle_pair.json" --out "$work/x.stl" >/dev/null 2>&1; [ $? -eq 1 ] || { echo "unknown export format should exit 1"; fail=1; }
exit $fail
