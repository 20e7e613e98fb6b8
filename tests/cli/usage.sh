#!/usr/bin/env bash
# Every subcommand answers --help with exit 0; --version works; unknown commands are usage errors (2).
set -uo pipefail
cli=$1
fail=0
"$cli" --version | grep -q "^seamster-cli [0-9]" || { echo "FAIL: --version"; fail=1; }
"$cli" --help >/dev/null || { echo "FAIL: --help"; fail=1; }
"$cli" frobnicate 2>/dev/null; [ $? -eq 2 ] || { echo "FAIL: unknown command is not exit 2"; fail=1; }
"$cli" 2>/dev/null; [ $? -eq 2 ] || { echo "FAIL: no command is not exit 2"; fail=1; }
for cmd in $("$cli" --help | awk '/^Commands:/{on=1; next} on && /^  [a-z]/{print $1}'); do
  "$cli" "$cmd" --help | grep -q "^Usage: seamster-cli $cmd" || { echo "FAIL: $cmd --help"; fail=1; }
done
exit $fail
