#!/usr/bin/env bash
# Runs a small species case (the V4 slab, coarse and short) and reads its species outputs with meshio,
# VTK and numpy (species_outputs_check.py): C.<name> arrays, species totals in history.csv, line probe.
set -eu
porosph="$1"
python="$2"
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$porosph" run "$here/../../tutorials/diffusion-slab" --quiet --output "$tmp/out" --threads 2 \
  --set particles.dp=0.01 --set "domain.max=[0.12, 1.0]" --set time.end=0.1 --set "time.output_times=[0.05, 0.1]"
"$python" "$here/species_outputs_check.py" "$tmp/out"
