#!/usr/bin/env bash
# seamster-cli validate over the examples (exit 0) and over every invalid fixture (exit 1, an "error:"
# line naming a location). Used by ctest and, under AddressSanitizer, by scripts/test.sh.
set -uo pipefail
shopt -s nullglob
cli=$1
root="$(cd "$(dirname "$0")/../.." && pwd)"
fail=0
"$cli" validate --quiet "$root"/patterns/*.json "$root"/patterns/*/*.json || { echo "FAIL: examples do not validate"; fail=1; }
count=0
for f in "$root"/tests/data/invalid/*.json; do
  count=$((count + 1))
  err=$("$cli" validate "$f" 2>&1 >/dev/null)
  code=$?
  if [ "$code" -ne 1 ]; then
    echo "FAIL: $f exited $code (expected 1)"; fail=1
  elif ! grep -qE "^error: .*$(basename "$f"): (/|line )" <<<"$err"; then
    echo "FAIL: $f: no located error message: $err"; fail=1
  fi
done
"$cli" validate 2>/dev/null; [ $? -eq 2 ] || { echo "FAIL: no file is not a usage error"; fail=1; }
"$cli" validate --bogus x 2>/dev/null; [ $? -eq 2 ] || { echo "FAIL: unknown option is not a usage error"; fail=1; }
[ "$fail" -eq 0 ] || exit 1
echo "validate_all: every one of $count invalid files refused with a located error; examples valid"
