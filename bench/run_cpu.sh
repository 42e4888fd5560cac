#!/usr/bin/env bash
# CPU benchmarks of bench/RESULTS.md: each case for a fixed number of steps on all cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench="$root/build/bench/porosph-bench"
[ -x "$bench" ] || { echo "build first: setup/build.sh" >&2; exit 2; }
threads=${THREADS:-$(nproc)}
for c in dambreak2d periodic_box2d periodic_box3d; do
  echo "== $c"
  "$bench" "$root/bench/$c" --threads "$threads" --steps 200 --warmup 20
done
echo "== dambreak3d (dp = 0.01 m for the CPU)"
"$bench" "$root/bench/dambreak3d" --threads "$threads" --steps 50 --warmup 5 --set particles.dp=0.01
echo "== dambreak2d with the symplectic integrator"
"$bench" "$root/bench/dambreak2d" --threads "$threads" --steps 200 --warmup 20 --set 'time.integrator="symplectic"'
echo "== drainage3d (dp = 1e-4 m for the CPU: 80 k particles, two phases, the sweeps of the multiphase set)"
"$bench" "$root/bench/drainage3d" --threads "$threads" --steps 20 --warmup 2 --set particles.dp=1e-4
