#!/usr/bin/env bash
# Builds the CPU code with AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, build-asan/) and
# runs the unit tests, the transport and term-set validation tests (double and cpu-float backends), a
# short multiphase run and the command-line checks under them. Any report fails the script.
# The preset builds with clang: gcc 12 took four minutes per CPU stepper under the sanitizers, 11 of the
# suite's 31 minutes on two cores, where clang takes half a minute.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
log=$(mktemp)
if ! { cmake --preset asan -DPOROSPH_ENABLE_GMSH=OFF && cmake --build --preset asan -j "$(nproc)" \
  --target unit_tests multiphase_unit_tests validation_tests porosph; } >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "sanitize: the ASan + UBSan build (build-asan/) failed; its last lines are above" >&2
  rm -f "$log"
  exit 1
fi
rm -f "$log"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
build-asan/tests/unit_tests --gtest_brief=1
build-asan/tests/multiphase_unit_tests --gtest_brief=1
# The validation tests that read written series back (one read its frame through a dangling reference
# and passed for weeks without ASan) and the term-set sums, on the double backend and on cpu-float (the
# GPU's storage and loops: cell-relative positions, x-ordered and masked row walks): about two minutes.
# The channel-flow and rest-box cases would add minutes under ASan for code these already run, so they
# stay in ctest only.
build-asan/tests/validation_tests --gtest_brief=1 --gtest_filter='Backends/Transport.*/cpu*:Backends/TermSets.*/cpu*:TermSetOf.*:BackendAgreement.CpuFloatLoopVariants*:BackendAgreement.CpuFloatXOrderIn3D'
# a few steps of a two-phase case with pairwise forces, a contact angle, shifting and adaptive h
mp=$(mktemp -d)
trap 'rm -rf "$mp"' EXIT
cp tests/fuzz/corpus/case_reader/sessile_adaptive.toml "$mp/case.toml"
build-asan/solver/porosph run "$mp" --set time.end=0.005 --threads 2 --quiet
tests/endtoend/cli.sh build-asan/solver/porosph
echo "sanitize: unit tests, transport and term-set validation tests, a multiphase run and CLI checks clean under ASan + UBSan"
