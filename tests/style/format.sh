#!/usr/bin/env bash
# The C++ sources follow the committed .clang-format: clang-format would change nothing. Lists the files
# it would change; skips (77) where clang-format is missing.
set -uo pipefail
root="$1"
command -v clang-format >/dev/null || { echo "clang-format not installed"; exit 77; }
cd "$root"
mapfile -t files < <(find solver meshing foamTools bench tests -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.cu' -o -name '*.cuh' \) | sort)
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then echo "not formatted: $f"; bad=1; fi
done
[ $bad = 0 ] && echo "${#files[@]} files formatted as .clang-format says" || echo "fix with: clang-format -i FILE"
exit $bad
