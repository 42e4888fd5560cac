#!/usr/bin/env bash
# Everything the GPU machine runs in one go (device time is scarce): build, GPU tests, compute-sanitizer,
# a GPU restart check, the card's two ceilings and the benchmarks of bench/RESULTS.md; optionally the 3D
# pairwise calibration and multiphase tutorials at resolutions too costly for 2 cores. Logs go to $OUT
# (or ./gpu-logs). Header-only dependencies and GoogleTest's source come from .deps/ (bench/README.md).
# SECTIONS picks and orders the parts (default: tests sanitizers restart bench); each part is cut off
# after its time in seconds (TIME_<part>) so that one slow part cannot take the others' results with it.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/gpu-logs}
mkdir -p "$out"
cd "$root"
export POROSPH_SOURCE_DIR="$root"
# shellcheck source=bench/gpu_targets.sh
. "$root/bench/gpu_targets.sh"
log() { echo "== $* ($(date +%T))" | tee -a "$out/summary.txt"; }
nvidia-smi --query-gpu=name,memory.total,clocks.max.sm,driver_version --format=csv | tee -a "$out/summary.txt"
build=${BUILD:-build-gpu}
tests_bin="$build/tests/validation_tests"
mp_tests_bin="$build/tests/multiphase_tests"
bench="$build/bench/porosph-bench"
roofline="$build/bench/gpu-roofline"
porosph="$build/solver/porosph"
# PREBUILT_TAR=FILE: the archive of bench/prebuild_gpu.sh, unpacked here as PREBUILT and PREBUILT_VARIANTS.
if [ -n "${PREBUILT_TAR:-}" ]; then
  PREBUILT=/tmp/porosph-prebuilt
  rm -rf "$PREBUILT" && mkdir -p "$PREBUILT" && tar -xJf "$PREBUILT_TAR" -C "$PREBUILT" &&
    PREBUILT_VARIANTS=$PREBUILT/variants && log "unpacked $PREBUILT_TAR (commit $(head -1 "$PREBUILT/COMMIT" 2>/dev/null))"
fi
# PREBUILT=DIR: binaries built elsewhere for sm_90 (saves the build's device time); used if every target
# is there and the tests start.
prebuilt_complete() {
  local t
  for t in "${gpu_targets[@]}"; do [ -x "$PREBUILT/$t" ] || { log "prebuilt: no $PREBUILT/$t"; return 1; }; done
  LD_LIBRARY_PATH="$PREBUILT" "$PREBUILT/validation_tests" --gtest_list_tests >/dev/null 2>&1
}
if [ -n "${PREBUILT:-}" ] && prebuilt_complete; then
  export LD_LIBRARY_PATH="$PREBUILT${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  tests_bin="$PREBUILT/validation_tests" bench="$PREBUILT/porosph-bench" roofline="$PREBUILT/gpu-roofline"
  mp_tests_bin="$PREBUILT/multiphase_tests" porosph="$PREBUILT/porosph"
  SKIP_BUILD=1
  log "using prebuilt binaries from $PREBUILT"
fi
# cmake_build DIR LOG "EXTRA CMAKE ARGUMENTS" TARGET...: a Release build for sm_90 with the carried
# dependencies; the log's tail on failure.
cmake_build() {
  local dir=$1 logf=$2 extra=$3
  shift 3
  # shellcheck disable=SC2086 # extra holds whole arguments
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOROSPH_CUDA_ARCHITECTURES=90 $extra \
    -DCMAKE_PREFIX_PATH="$root/.deps/root/usr" -DPOROSPH_GTEST_SOURCE="$root/.deps/googletest" >"$logf" 2>&1 &&
    cmake --build "$dir" -j "$(nproc)" --target "$@" >>"$logf" 2>&1 || { tail -40 "$logf"; return 1; }
}
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  log build
  cmake_build "$build" "$out/build.log" "" "${gpu_targets[@]}" || exit 1
fi
case "$porosph" in /*) ;; *) porosph="$root/$porosph" ;; esac

# timed COMMAND...: one benchmark run (COMMAND: porosph-bench, a case and its options, perhaps behind
# timeout) with the protocol of bench/RESULTS.md, 200 timed steps (STEPS) after 20 warm-up, its output
# into the summary; timed_tail the same, its last five lines only (wall time, throughput, state, memory,
# stages).
timed() { "$@" --device cuda --steps "${STEPS:-200}" --warmup 20 2>&1 | tee -a "$out/summary.txt"; }
timed_tail() { "$@" --device cuda --steps "${STEPS:-200}" --warmup 20 2>&1 | tail -5 | tee -a "$out/summary.txt"; }

# nsight_compute PART: the path of Nsight Compute's ncu; fails, saying so in the summary, where there is none.
nsight_compute() {
  local ncu
  ncu=$(command -v ncu || ls /usr/local/cuda/bin/ncu 2>/dev/null | head -1)
  [ -n "$ncu" ] || { echo "$1: no ncu on this machine" | tee -a "$out/summary.txt" >&2; return 1; }
  echo "$ncu"
}

# A validation test log's verdicts and the figures it prints, into the summary.
validation_lines() {
  grep -E "^\[  (PASSED|FAILED) |OK \]|FAILED \]|relative L2|difference" "$1" | tee -a "$out/summary.txt"
}

# gpu_tests NAME UNIT VALIDATION MULTIPHASE: one build's GPU unit, validation and multiphase tests, logged
# as $out/NAME_*.log.
gpu_tests() {
  log "$1: gpu unit tests"
  "$2" >"$out/$1_unit.log" 2>&1
  grep -E "^\[  (PASSED|FAILED) |FAILED \]" "$out/$1_unit.log" | tee -a "$out/summary.txt"
  log "$1: gpu tests"
  "$3" --gtest_filter='*/cuda*:BackendAgreement.Cuda*:SeedResolutionGpu.*' >"$out/$1_tests.log" 2>&1
  validation_lines "$out/$1_tests.log"
  log "$1: gpu multiphase tests"
  "$4" --gtest_filter='*/cuda' >"$out/$1_multiphase.log" 2>&1
  grep -E "^\[  (PASSED|FAILED) |OK \]|FAILED \]" "$out/$1_multiphase.log" | tee -a "$out/summary.txt"
}

# The figures that matter most, in the order they matter, for a call with little device time: the 3D dam
# break at dp = 0.0035 (the issue's target case; with the CUDA backend's default, cells in x order, and
# without), the GPU agreement, term-set and rest-box tests, the card's ceilings, the other sizes, the
# porous channel and the viscous 3D box.
part_quick() {
  b() {
    log "$*"
    timed timeout 60 "$bench" "$@"
  }
  b bench/dambreak3d --set particles.dp=0.0035
  b bench/dambreak3d --set particles.dp=0.0035 --no-x-order
  log "gpu agreement, term-set and rest-box tests"
  timeout -k 5 60 "$tests_bin" --gtest_filter='*TermSets*/cuda:BackendAgreement.Cuda*:*RestBox*/cuda' \
    >"$out/quick_tests.log" 2>&1
  validation_lines "$out/quick_tests.log"
  timeout 20 "$roofline" | tee -a "$out/summary.txt"
  for dp in 0.005 0.003; do b bench/dambreak3d --set particles.dp=$dp; done
  b bench/porous_channel2d
  b bench/periodic_box3d_viscous
  b bench/dambreak3d --set particles.dp=0.00185
}

part_tests() {
  gpu_tests gpu "$(dirname "$tests_bin")/gpu_unit_tests" "$tests_bin" "$mp_tests_bin"
}

part_sanitizers() {
  log compute-sanitizer
  # the single-phase kernels (rest box), the species kernels (fixed-value wall ghosts, miscible update)
  # and the multiphase ones (adaptive h, pairwise forces)
  for tool in ${SANITIZERS:-memcheck racecheck}; do
    compute-sanitizer --tool $tool --error-exitcode 9 "$tests_bin" \
      --gtest_filter='Backends/RestBox.*/cuda' >"$out/sanitizer_$tool.log" 2>&1
    echo "$tool rest box exit $? : $(grep -E 'ERROR SUMMARY|RACECHECK SUMMARY|hazards displayed' "$out/sanitizer_$tool.log" | tail -1)" | tee -a "$out/summary.txt"
    compute-sanitizer --tool $tool --error-exitcode 9 "$tests_bin" \
      --gtest_filter='Backends/Transport.FixedConcentrationWall/cuda:Backends/Transport.MiscibleDisc*/cuda' \
      >"$out/sanitizer_species_$tool.log" 2>&1
    echo "$tool species exit $? : $(grep -E 'ERROR SUMMARY|RACECHECK SUMMARY|hazards displayed' "$out/sanitizer_species_$tool.log" | tail -1)" |
      tee -a "$out/summary.txt"
    compute-sanitizer --tool $tool --error-exitcode 9 "$mp_tests_bin" \
      --gtest_filter='Backends/AdaptiveH.*/cuda:Backends/Laplace.*/cuda' >"$out/sanitizer_multiphase_$tool.log" 2>&1
    echo "$tool multiphase exit $? : $(grep -E 'ERROR SUMMARY|RACECHECK SUMMARY|hazards displayed' "$out/sanitizer_multiphase_$tool.log" | tail -1)" |
      tee -a "$out/summary.txt"
  done
}

# A run restarted from its mid-run checkpoint against the uninterrupted run (the issue asks for the GPU's
# tolerance; the CUDA backend sums each particle's neighbours in a fixed order, without atomics).
part_restart() {
  log "gpu restart (couette, two-layer-poiseuille)"
  for c in couette two-layer-poiseuille; do
    r=/tmp/gpu-restart-$c
    rm -rf "$r" && mkdir -p "$r"
    a=(--device cuda --set output.checkpoint_interval=0.05 --set time.end=0.1 --set "time.output_times=[0.05, 0.1]" --quiet)
    "$porosph" run "tutorials/$c" "${a[@]}" --output "$r/full" &&
      cp -r "$r/full" "$r/resumed" && rm -f "$r/resumed/particles_0002.vtu" &&
      "$porosph" run "tutorials/$c" "${a[@]}" --output "$r/resumed" --restart "$r/resumed/checkpoint.prev.bin"
    if cmp -s "$r/full/particles_0002.vtu" "$r/resumed/particles_0002.vtu"; then
      echo "gpu restart $c: particles_0002.vtu identical (bit for bit)" | tee -a "$out/summary.txt"
    else
      echo "gpu restart $c: particles_0002.vtu DIFFERS" | tee -a "$out/summary.txt"
    fi
  done
}

part_bench() {
  log roofline
  "$roofline" | tee -a "$out/summary.txt"
  # the sweep variants and the 2D cases first, the spacings last (the finest takes longest to set up)
  for r in ${BENCH_REACHES:-1 2}; do
    log "dambreak3d dp=0.0035 --reach $r --no-cull (every adjacent cell, also those beyond reach)"
    timed "$bench" bench/dambreak3d --set particles.dp=0.0035 --reach $r --no-cull
    [ "${CELL_BY_CELL:-1}" = 1 ] || continue
    log "dambreak3d dp=0.0035 --reach $r --cell-by-cell (the sweep before rows)"
    timed "$bench" bench/dambreak3d --set particles.dp=0.0035 --reach $r --cell-by-cell
  done
  for r in 1 2; do
    log "porous_channel2d --reach $r"
    timed "$bench" bench/porous_channel2d --reach $r
  done
  log dambreak2d
  timed "$bench" bench/dambreak2d
  log "drainage3d (two phases, the sweeps of the multiphase set)"
  timed "$bench" bench/drainage3d
  # cells of one support (reach 1) and of half a support (reach 2) at each spacing
  for dp in ${DAMBREAK_DPS:-0.005 0.0035 0.003 0.00185}; do
    for r in ${BENCH_REACHES:-1 2}; do
      log "dambreak3d dp=$dp --reach $r"
      timed "$bench" bench/dambreak3d --set particles.dp=$dp --reach $r
    done
  done
}

# The same 3D and 2D benchmarks with another build's porosph-bench (BASELINE=DIR, e.g. the previous
# commit's prebuilt binaries), for a comparison on the same card in the same call.
part_baseline() {
  [ -x "${BASELINE:-}/porosph-bench" ] || { echo "baseline: no BASELINE/porosph-bench" | tee -a "$out/summary.txt"; return; }
  for r in 1 2; do
    log "baseline ($BASELINE) dambreak3d dp=0.0035 --reach $r"
    LD_LIBRARY_PATH="$BASELINE" timed "$BASELINE/porosph-bench" bench/dambreak3d --set particles.dp=0.0035 --reach $r
  done
  log "baseline ($BASELINE) porous_channel2d"
  LD_LIBRARY_PATH="$BASELINE" timed "$BASELINE/porosph-bench" bench/porous_channel2d
}

# The batched fluid and wall sweeps (CMake option POROSPH_GPU_BATCHED_SWEEP) against this build, on the
# same card in the same call: the GPU unit, validation and multiphase tests with the batched build, then
# both builds' benchmarks. PREBUILT_BATCHED=DIR: its binaries built elsewhere (flat, as PREBUILT).
part_batched() {
  local bb=${PREBUILT_BATCHED:-}
  if [ -z "$bb" ]; then
    bb=${BATCHED_BUILD:-build-gpu-batched}
    log "build (batched sweeps)"
    cmake_build "$bb" "$out/build-batched.log" -DPOROSPH_GPU_BATCHED_SWEEP=ON porosph-bench validation_tests \
      multiphase_tests gpu_unit_tests || return
  fi
  bin() { for f in "$bb/$1" "$bb/bench/$1" "$bb/tests/$1"; do [ -x "$f" ] && { echo "$f"; return; }; done; }
  gpu_tests batched "$(bin gpu_unit_tests)" "$(bin validation_tests)" "$(bin multiphase_tests)"
  for round in 1 2; do
    for b in "$bench" "$(bin porosph-bench)"; do
      log "round $round: $b dambreak3d dp=0.0035"
      timed_tail "$b" bench/dambreak3d --set particles.dp=0.0035
      log "round $round: $b porous_channel2d"
      timed_tail "$b" bench/porous_channel2d
    done
  done
}

# The candidate loops that are compiled into the CUDA sweeps only on request (bench/README.md): a build
# with POROSPH_GPU_X_ORDER_SWEEP (the x order in 2D too) and POROSPH_GPU_ROW_MASK_SWEEP (VARIANTS_BUILD=DIR,
# built here when unset; PREBUILT_VARIANTS=DIR for its porosph-bench built elsewhere) against this build's
# default sweeps (cells in x order in 3D) and its plain loop, alternating, twice, on the 3D dam break at
# dp = 0.0035 and the 2D porous channel.
part_variants() {
  # shellcheck source=bench/gpu_targets.sh
  . "$root/bench/gpu_targets.sh"  # arrays are not exported to a part run under its time limit
  local vb=${PREBUILT_VARIANTS:-}
  if [ -z "$vb" ]; then
    vb=${VARIANTS_BUILD:-build-gpu-variants}
    log "build (x-order and row-mask sweeps)"
    cmake_build "$vb" "$out/build-variants.log" "${gpu_variant_options[*]}" porosph-bench || return
    vb=$vb/bench
  fi
  for round in 1 2; do
    for c in "bench/dambreak3d --set particles.dp=0.0035" bench/porous_channel2d; do
      # shellcheck disable=SC2086 # c holds the case and its options
      for v in "$bench|" "$bench|--no-x-order" "$vb/porosph-bench|--no-x-order" "$vb/porosph-bench|--x-order" \
        "$vb/porosph-bench|--row-masks --no-x-order"; do
        log "round $round: ${v%%|*} $c ${v#*|}"
        timed_tail ${v%%|*} $c ${v#*|}
      done
    done
  done
}

# The multiphase sweeps: bench/drainage3d with the sweeps built for the multiphase set and with the
# generic ones (--generic-terms), alternated, twice, under the symplectic step (a density and a momentum
# sweep) and under Verlet (one fused sweep). MP_BENCHES: more "BINARY|OPTIONS" entries timed in the same
# rounds, e.g. porosph-bench builds with another POROSPH_MULTIPHASE_MIN_BLOCKS (backends/cuda).
part_multiphase() {
  local v integrator
  for round in 1 2; do
    for integrator in symplectic verlet; do
      for v in "$bench|" "$bench|--generic-terms" ${MP_BENCHES:-}; do
        log "round $round: ${v%%|*} drainage3d ($integrator) ${v#*|}"
        # shellcheck disable=SC2086 # the options are words
        timed_tail "${v%%|*}" bench/drainage3d --set "time.integrator=\"$integrator\"" ${v#*|}
      done
    done
  done
}

# Nsight Compute counters of the fluid sweep and the wall pass (3D dam break, dp = 0.0035): executed
# fp32 adds, multiplies and FMAs (flops = add + mul + 2 fma), bytes moved at DRAM, L2 and L1, and the
# busiest unit's share of its peak, which is what the roof fraction in bench/RESULTS.md comes from.
# PROFILE_CLOCKS=none profiles at the clocks the card runs at (gpu-roofline's fp32 rate is measured at
# those); ncu's default locks them at base.
part_profile() {
  local ncu
  ncu=$(nsight_compute profile) || return 0
  for r in ${PROFILE_REACH:-1 2}; do
    log "ncu dambreak3d dp=0.0035 --reach $r"
    "$ncu" --clock-control "${PROFILE_CLOCKS:-base}" --kernel-name-base demangled --kernel-name regex:'FluidPass|WallPassFunctor' --launch-skip 4 --launch-count 2 --csv \
      --metrics gpu__time_duration.sum,sm__sass_thread_inst_executed_op_ffma_pred_on.sum,sm__sass_thread_inst_executed_op_fadd_pred_on.sum,sm__sass_thread_inst_executed_op_fmul_pred_on.sum,sm__sass_thread_inst_executed_op_mufu_pred_on.sum,dram__bytes.sum,lts__t_bytes.sum,l1tex__t_bytes.sum,sm__throughput.avg.pct_of_peak_sustained_elapsed,l1tex__throughput.avg.pct_of_peak_sustained_elapsed,sm__warps_active.avg.pct_of_peak_sustained_active,sm__inst_executed_pipe_lsu.avg.pct_of_peak_sustained_active \
      "$bench" bench/dambreak3d --device cuda --steps 3 --warmup 2 --set particles.dp=0.0035 --reach $r \
      >"$out/ncu_reach$r.csv" 2>&1
    grep -E '"(gpu__time|sm__sass|dram__|lts__|l1tex__|sm__throughput|sm__warps|sm__inst)' "$out/ncu_reach$r.csv" |
      awk -F'","' '{k = ($5 ~ /FluidPass/) ? "fluid sweep" : "wall pass"; print $1 "\" " k ": " $(NF-2) " = " $NF " " $(NF-1)}' |
      tee -a "$out/summary.txt"
    tail -3 "$out/ncu_reach$r.csv" | tee -a "$out/summary.txt"
  done
}

# Nsight Compute's per-instruction counters of one 3D fluid sweep (dam break, dp = 0.0035, the card's own
# clocks), with the instruction mix, warp states and scheduler figures: bench/sass_mix.py reads the
# exported source page (where the issue slots go, block by block). The reports come back too.
# SASS_RUNS="TAG|BINARY|OPTIONS;..." profiles other builds or loops (default: this build's sweep; an
# empty BINARY is this build's porosph-bench).
part_sass() {
  local ncu tag bin args r runs
  ncu=$(nsight_compute sass) || return 0
  IFS=';' read -ra runs <<<"${SASS_RUNS:-default||}"
  for r in "${runs[@]}"; do
    IFS='|' read -r tag bin args <<<"$r"
    bin=${bin:-$bench}
    log "ncu source counters, 3D fluid sweep dp=0.0035: $tag ($bin $args)"
    # shellcheck disable=SC2086 # args holds whole options
    "$ncu" --clock-control none --kernel-name-base demangled --kernel-name regex:'FluidPass<[(]int[)]3' --launch-skip 2 \
      --launch-count 1 --import-source no --section SourceCounters --section InstructionStats \
      --section WarpStateStats --section SchedulerStats --section LaunchStats --section Occupancy \
      --section SpeedOfLight -f -o "$out/fluid3d_$tag" \
      "$bin" bench/dambreak3d --device cuda --steps 4 --warmup 1 --set particles.dp=0.0035 $args \
      >"$out/ncu_sass_$tag.log" 2>&1
    tail -3 "$out/ncu_sass_$tag.log" | tee -a "$out/summary.txt"
    "$ncu" --import "$out/fluid3d_$tag.ncu-rep" --page source --csv --print-source sass >"$out/fluid3d_${tag}_sass.csv" 2>&1
    "$ncu" --import "$out/fluid3d_$tag.ncu-rep" --page details --csv >"$out/fluid3d_${tag}_details.csv" 2>&1
    grep -E '"(Duration|Registers Per Thread|Achieved Occupancy|Issued Warp Per Scheduler|No Eligible|Active Warps Per Scheduler|Eligible Warps Per Scheduler|Warp Cycles Per Issued Instruction|Avg. Active Threads Per Warp|Avg. Not Predicated Off Threads Per Warp|Executed Instructions|Compute \(SM\) Throughput)"' \
      "$out/fluid3d_${tag}_details.csv" | awk -F'","' '{print $(NF-2) " = " $NF " " $(NF-1)}' | tee -a "$out/summary.txt"
    command -v python3 >/dev/null && python3 bench/sass_mix.py "$out/fluid3d_${tag}_sass.csv" 2>&1 | tee -a "$out/summary.txt"
  done
}

# Nsight Compute's duration of every kernel of a few steps (KERNEL_CASES, default the porous channel and
# the 3D dam break at dp = 0.0035; the card's own clocks): bench/kernel_times.py groups them by stage, which
# splits the neighbour stage (cell keys, sort, cell ranges, gathers) that porosph-bench only times whole.
part_kernels() {
  local ncu tag c cases
  ncu=$(nsight_compute kernels) || return 0
  IFS=';' read -ra cases <<<"${KERNEL_CASES:-porous2d|bench/porous_channel2d;dambreak3d|bench/dambreak3d --set particles.dp=0.0035}"
  for c in "${cases[@]}"; do
    tag=${c%%|*}
    log "ncu kernel durations: ${c#*|}"
    # shellcheck disable=SC2086 # the case holds whole options
    "$ncu" --clock-control none --kernel-name-base demangled --metrics gpu__time_duration.sum --csv \
      "$bench" ${c#*|} --device cuda --steps 4 --warmup 1 >"$out/kernels_$tag.csv" 2>"$out/kernels_$tag.log"
    command -v python3 >/dev/null && python3 bench/kernel_times.py "$out/kernels_$tag.csv" 2>&1 | tee -a "$out/summary.txt"
  done
}

# The 3D Young-Laplace calibration (tutorials/pairwise-calibration), at h/dp = 2 as well (--full-3d).
part_calibration() {
  log "pairwise calibration, 3D drops at h/dp = 1.5 and 2"
  (cd tutorials/pairwise-calibration &&
    PYTHONUNBUFFERED=1 ${PYTHON:-python3} calibrate.py --porosph "$porosph" --device cuda --full-3d \
      --reuse 2d,sessile --work /tmp/calibration 2>&1 | tee -a "$out/summary.txt"
    cp laplace_3d.csv calibration.json calibration.png "$out/" 2>/dev/null)
}

# Multiphase tutorials at finer spacings than 2 cores allow (MP_DAMBREAK_DPS, MP_BATCHELOR_DPS, MP_HYSING_DP).
part_tutorials() {
  export POROSPH="$porosph" PYTHON=${PYTHON:-python3}
  for dp in ${MP_DAMBREAK_DPS:-0.005 0.0025}; do
    log "dambreak-two-phase DP=$dp"
    (cd tutorials/dambreak-two-phase && DP=$dp ./Allrun --device cuda --quiet 2>&1 | tail -4 | tee -a "$out/summary.txt"
      cp front.png "$out/front-$dp.png"; cp phases.png "$out/phases-$dp.png")
  done
  for dp in ${MP_BATCHELOR_DPS:-0.005}; do
    log "rising-bubble HYSING_DP=${MP_HYSING_DP:-0.0125} BATCHELOR_DP=$dp"
    (cd tutorials/rising-bubble && HYSING_DP=${MP_HYSING_DP:-0.0125} BATCHELOR_DP=$dp ./Allrun --device cuda --quiet 2>&1 |
      tail -8 | tee -a "$out/summary.txt"
      cp hysing.png "$out/hysing-${MP_HYSING_DP:-0.0125}.png"; cp batchelor.png "$out/batchelor-$dp.png")
  done
}

for part in ${SECTIONS:-tests sanitizers restart bench}; do
  limit_var="TIME_$part"
  limit=${!limit_var:-0}
  if [ "$limit" -gt 0 ]; then
    export -f log cmake_build timed timed_tail validation_lines gpu_tests nsight_compute "part_$part"
    export out tests_bin mp_tests_bin bench roofline porosph root BASELINE PREBUILT_BATCHED BATCHED_BUILD \
      PREBUILT_VARIANTS VARIANTS_BUILD
    # -k: a test binary that turns the SIGTERM into a clean stop and goes on with its next test is killed
    timeout -k 5 "$limit" bash -c "part_$part" || echo "part $part: exit $? (124: cut off after $limit s)" | tee -a "$out/summary.txt"
  else
    "part_$part"
  fi
done
log done
