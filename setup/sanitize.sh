#!/usr/bin/env bash
# Builds the CPU code with AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, build-asan/) and
# runs the unit tests and the command-line checks under them. Any report fails the script.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cmake --preset asan -DPOROSPH_ENABLE_GMSH=OFF >/dev/null
cmake --build --preset asan -j "$(nproc)" --target unit_tests porosph >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
build-asan/tests/unit_tests --gtest_brief=1
tests/endtoend/cli.sh build-asan/solver/porosph
echo "sanitize: unit tests and CLI checks clean under ASan + UBSan"
