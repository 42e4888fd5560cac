#!/usr/bin/env bash
# Builds, on this machine (no GPU needed), everything bench/run_gpu.sh runs on the GPU machine, and packs
# it into one archive to carry there: a GPU call then spends no device time on building, and a failed start
# costs nothing to redo. Usage: bench/prebuild_gpu.sh [DIR] (default .gpu, which .git/info/exclude should
# ignore); on the GPU machine: PREBUILT_TAR=DIR/bin.tar.xz bench/run_gpu.sh, carrying DIR.
# The default build for sm_90 (tests, benchmark, roofline, solver) and, for the 'variants' part, the
# benchmark alone with the sweeps that are compiled only on request. libstdc++ is linked statically and
# libgomp travels along, so the binaries start on the GPU machine's own distribution. PREBUILD_CMAKE_ARGS
# (words) go to both configurations, for example to run the GPU tests on a loop that is off by default;
# a build whose arguments differ from its last ones is configured afresh, so that none stays cached.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$(realpath -m "${1:-$root/.gpu}")
cd "$root"
# shellcheck source=bench/gpu_targets.sh
. bench/gpu_targets.sh
common=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DPOROSPH_CUDA_ARCHITECTURES=90 -DPOROSPH_ENABLE_GMSH=OFF
  "-DCMAKE_EXE_LINKER_FLAGS=-static-libstdc++ -static-libgcc")
jobs=$(nproc)
# shellcheck disable=SC2206
extra=(${PREBUILD_CMAKE_ARGS:-})
# configure DIR ARGS...: with a fresh cache where PREBUILD_CMAKE_ARGS differ from DIR's last ones (or DIR
# was not configured by this script, whose arguments are then unknown)
configure() {
  local dir=$1 fresh=()
  shift
  [ "$(cat "$dir/prebuild-args" 2>/dev/null || echo "(unknown)")" = "${PREBUILD_CMAKE_ARGS:-}" ] || fresh=(--fresh)
  cmake "${fresh[@]}" -S . -B "$dir" "$@" "${extra[@]}" >/dev/null
  echo "${PREBUILD_CMAKE_ARGS:-}" >"$dir/prebuild-args"
}
echo "prebuild: default build (build-gpu)"
configure build-gpu "${common[@]}"
cmake --build build-gpu -j "$jobs" --target "${gpu_targets[@]}"
echo "prebuild: variant sweeps (build-gpu-variants)"
configure build-gpu-variants "${common[@]}" -DPOROSPH_BUILD_TESTS=OFF "${gpu_variant_options[@]}"
cmake --build build-gpu-variants -j "$jobs" --target porosph-bench
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/variants"
for t in "${gpu_targets[@]}"; do
  f=$(find build-gpu/bench build-gpu/tests build-gpu/solver -maxdepth 1 -type f -name "$t")
  [ -n "$f" ] || { echo "prebuild: no $t in build-gpu" >&2; exit 1; }
  cp "$f" "$stage/"
done
cp build-gpu-variants/bench/porosph-bench "$stage/variants/"
gomp=$(ldd build-gpu/bench/porosph-bench | awk '/libgomp/ {print $3}')
[ -n "$gomp" ] && cp "$gomp" "$stage/" && cp "$gomp" "$stage/variants/"
strip "${gpu_targets[@]/#/$stage/}" "$stage"/variants/porosph-bench
git rev-parse --short HEAD >"$stage/COMMIT"
[ -n "${PREBUILD_CMAKE_ARGS:-}" ] && echo "+ $PREBUILD_CMAKE_ARGS" >>"$stage/COMMIT"
git diff --quiet HEAD || echo "+ uncommitted changes" >>"$stage/COMMIT"
mkdir -p "$dir"
tar -cJf "$dir/bin.tar.xz" -C "$stage" .
echo "prebuild: $dir/bin.tar.xz ($(du -h "$dir/bin.tar.xz" | cut -f1)), commit $(head -1 "$stage/COMMIT")"
