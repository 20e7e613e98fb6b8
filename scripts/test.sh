#!/usr/bin/env bash
# Builds Seamster with warnings as errors and runs the whole test suite (GUI tests under Xvfb). First the
# CLI runs over every invalid input under AddressSanitizer + UndefinedBehaviorSanitizer.
# This is README's second command and the only thing .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

# Sanitized core + CLI over the invalid-input set: nothing may crash, leak or hit undefined behaviour.
cmake --preset asan
cmake --build --preset asan -j "$jobs" --target seamster-cli
bash tests/cli/validate_all.sh build-asan/src/cli/seamster-cli

cmake --preset ci
cmake --build --preset ci -j "$jobs"
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset ci -j "$jobs"
