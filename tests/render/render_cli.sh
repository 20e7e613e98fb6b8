#!/usr/bin/env bash
# seamster-cli render: bad input gives an error line and exit 1 (invalid input) or 2 (usage), never a crash;
# good input writes a PNG of the requested size.
set -uo pipefail
cli=$1 patterns=$2 shared=$3
skirt=$patterns/skirt_two_panel.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

expect() {  # expect CODE DESCRIPTION ARGS...
  local code=$1 what=$2
  shift 2
  "$cli" render "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then
    echo "FAIL: $what: exit $got, expected $code"; cat "$tmp/err"; fail=1
  elif [ "$code" -ne 0 ] && ! grep -q "^error: " "$tmp/err"; then
    echo "FAIL: $what: no 'error:' line"; cat "$tmp/err"; fail=1
  fi
}

echo "not a garment" >"$tmp/garment.txt"
expect 1 "missing garment file" "$tmp/nope.json" --out "$tmp/a.png"
expect 1 "unsupported garment format" "$tmp/garment.txt" --out "$tmp/a.png"
expect 1 "missing body file" "$skirt" --body "$tmp/nope.obj" --out "$tmp/a.png"
expect 1 "unsupported body format" --body "$tmp/garment.txt" --out "$tmp/a.png"
expect 1 "unwritable output" "$skirt" --out "$tmp/no/such/dir/a.png"
echo "glTF but not really" >"$tmp/garbage.glb"
expect 1 "unreadable garment mesh" "$tmp/garbage.glb" --out "$tmp/a.png"
expect 2 "size 0x0" "$skirt" --out "$tmp/a.png" --size 0x0
expect 2 "size without x" "$skirt" --out "$tmp/a.png" --size 640
expect 2 "size not a number" "$skirt" --out "$tmp/a.png" --size axb
expect 2 "size too large" "$skirt" --out "$tmp/a.png" --size 100000x10
expect 2 "bogus view" "$skirt" --out "$tmp/a.png" --view bogus
expect 2 "no --out" "$skirt"
expect 2 "nothing to render" --out "$tmp/a.png"
expect 2 "two garments" "$skirt" "$skirt" --out "$tmp/a.png"
expect 2 "supersampling out of range" "$skirt" --out "$tmp/a.png" --supersampling 9
expect 2 "too many samples" "$skirt" --out "$tmp/a.png" --size 4096x4096 --supersampling 4
[ -e "$tmp/a.png" ] && { echo "FAIL: a failed render left a file behind"; fail=1; }

expect 0 "skirt alone" "$skirt" --out "$tmp/skirt.png" --size 64x96 --view three-quarter --wireframe
head -c 8 "$tmp/skirt.png" | od -An -c | grep -q "P   N   G" || { echo "FAIL: skirt.png is not a PNG"; fail=1; }
grep -q "64x96, three-quarter view" "$tmp/out" || { echo "FAIL: summary line"; cat "$tmp/out"; fail=1; }
# A garment mesh exported by `mesh --out` renders too (one mesh per panel).
"$cli" mesh "$skirt" --edge-length 30 --out "$tmp/skirt.glb" >/dev/null || { echo "FAIL: mesh export"; fail=1; }
expect 0 "exported garment mesh" "$tmp/skirt.glb" --out "$tmp/glb.png" --size 40x60
[ -s "$tmp/glb.png" ] || { echo "FAIL: glb.png not written"; fail=1; }
body=$shared/bodies/garmentcode/mean_all.obj
if [ -f "$body" ]; then
  expect 0 "skirt on the body" "$skirt" --body "$body" --out "$tmp/dressed.png" --size 50x70 --view side
else
  echo "skipping the dressed render: $body missing"
fi
exit $fail
