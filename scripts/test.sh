#!/usr/bin/env bash
# Builds Seamster with warnings as errors and runs the whole test suite (GUI tests under Xvfb). First the
# pattern-loading tests run under AddressSanitizer + UndefinedBehaviorSanitizer.
# This is README's second command and the only thing .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

# The loading path (parse, migrate, read, validate, GarmentCode import) under AddressSanitizer + UBSan:
# every invalid fixture, truncations of valid files and broken imports may not crash, leak or hit undefined
# behaviour. These are the code paths `seamster-cli validate` runs; building only them keeps CI short.
cmake --preset asan
cmake --build --preset asan -j "$jobs" --target test_io test_pattern test_geometry
for t in io/test_io pattern/test_pattern geometry/test_geometry; do
  build-asan/tests/$t --gtest_brief=1
done

cmake --preset ci
cmake --build --preset ci -j "$jobs"
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset ci -j "$jobs"
