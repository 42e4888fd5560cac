#!/usr/bin/env bash
# Runs a small case and reads its outputs with meshio and with VTK (outputs_check.py).
set -eu
porosph="$1"
python="$2"
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$porosph" run "$here/../../tutorials/couette" --quiet --output "$tmp/out" \
  --set particles.dp=5e-5 --set time.end=0.01 --set "time.output_times=[0.005, 0.01]"
"$python" "$here/outputs_check.py" "$tmp/out"
