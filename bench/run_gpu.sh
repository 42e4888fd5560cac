#!/usr/bin/env bash
# Everything the GPU machine runs in one go (device time is scarce): build, GPU tests, compute-sanitizer,
# the card's two ceilings, and the benchmarks of bench/RESULTS.md. Logs go to $OUT (or ./gpu-logs).
# Header-only dependencies and GoogleTest's source come from .deps/ (see bench/README.md).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/gpu-logs}
mkdir -p "$out"
cd "$root"
export POROSPH_SOURCE_DIR="$root"
log() { echo "== $*" | tee -a "$out/summary.txt"; }
nvidia-smi --query-gpu=name,memory.total,clocks.max.sm,driver_version --format=csv | tee -a "$out/summary.txt"
build=${BUILD:-build-gpu}
tests_bin="$build/tests/validation_tests"
bench="$build/bench/porosph-bench"
roofline="$build/bench/gpu-roofline"
# PREBUILT=DIR: binaries built elsewhere for sm_90 (saves the build's device time); used if they start.
if [ -n "${PREBUILT:-}" ] && LD_LIBRARY_PATH="$PREBUILT" "$PREBUILT/validation_tests" --gtest_list_tests >/dev/null 2>&1; then
  export LD_LIBRARY_PATH="$PREBUILT${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  tests_bin="$PREBUILT/validation_tests" bench="$PREBUILT/porosph-bench" roofline="$PREBUILT/gpu-roofline"
  SKIP_BUILD=1
  log "using prebuilt binaries from $PREBUILT"
fi
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  log build
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOROSPH_CUDA_ARCHITECTURES=90 \
    -DCMAKE_PREFIX_PATH="$root/.deps/root/usr" -DPOROSPH_GTEST_SOURCE="$root/.deps/googletest" >"$out/build.log" 2>&1 &&
    cmake --build "$build" -j "$(nproc)" --target porosph-bench gpu-roofline validation_tests \
      >>"$out/build.log" 2>&1 || { tail -40 "$out/build.log"; exit 1; }
fi
if [ "${SKIP_TESTS:-0}" != 1 ]; then
  log gpu tests
  "$tests_bin" --gtest_filter='*/cuda*:BackendAgreement.Cuda*:SeedResolutionGpu.*' >"$out/gpu_tests.log" 2>&1
  grep -E "^\[  (PASSED|FAILED) |OK \]|FAILED \]|relative L2|difference" "$out/gpu_tests.log" | tee -a "$out/summary.txt"
  log compute-sanitizer
  for tool in ${SANITIZERS:-memcheck racecheck}; do
    compute-sanitizer --tool $tool --error-exitcode 9 "$tests_bin" \
      --gtest_filter='Backends/RestBox.*/cuda' >"$out/sanitizer_$tool.log" 2>&1
    echo "$tool exit $? : $(grep -E 'ERROR SUMMARY' "$out/sanitizer_$tool.log" | tail -1)" | tee -a "$out/summary.txt"
  done
fi
log roofline
"$roofline" | tee -a "$out/summary.txt"
for dp in ${DAMBREAK_DPS:-0.005 0.0035 0.003 0.00185}; do
  log "dambreak3d dp=$dp"
  "$bench" bench/dambreak3d --device cuda --steps "${STEPS:-200}" --warmup 20 --set particles.dp=$dp 2>&1 |
    tee -a "$out/summary.txt"
done
log "dambreak3d dp=0.0035, cells of half a support"
"$bench" bench/dambreak3d --device cuda --steps "${STEPS:-200}" --warmup 20 --set particles.dp=0.0035 --reach 2 2>&1 |
  tee -a "$out/summary.txt"
log porous_channel2d
"$bench" bench/porous_channel2d --device cuda --steps "${STEPS:-200}" --warmup 20 2>&1 | tee -a "$out/summary.txt"
log dambreak2d
"$bench" bench/dambreak2d --device cuda --steps "${STEPS:-200}" --warmup 20 2>&1 | tee -a "$out/summary.txt"
