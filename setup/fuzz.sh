#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) in build-fuzz/
# and runs each for a bounded time (FUZZ_SECONDS, default 30) from the committed corpus. Any crash,
# sanitizer report or unexpected exception fails the script; the reproducer is left in build-fuzz/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${FUZZ_SECONDS:-30}
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOROSPH_ENABLE_CUDA=OFF -DPOROSPH_ENABLE_GMSH=OFF -DPOROSPH_BUILD_TESTS=OFF -DPOROSPH_BUILD_BENCH=OFF \
  -DPOROSPH_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="$san" >/dev/null
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_case_reader fuzz_particle_files >/dev/null
cd "$root/build-fuzz"
for target in fuzz_case_reader fuzz_particle_files; do
  corpus="$root/tests/fuzz/corpus/${target#fuzz_}"
  work="corpus-$target"
  mkdir -p "$work"
  echo "fuzz: $target for ${seconds}s (seed corpus $corpus)"
  OMP_NUM_THREADS=1 "./tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 "$work" "$corpus" 2>&1 | tail -12
done
echo "fuzz: no findings"
