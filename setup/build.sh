#!/usr/bin/env bash
# Configures and builds PoroSPH into build/ (Release; CUDA backend when nvcc is found).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset default >/dev/null
cmake --build --preset default -j "$jobs"
