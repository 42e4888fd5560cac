# Sourced by Allrun scripts: sets POROSPH to the solver executable (an explicit $POROSPH wins, then the
# repository's build folder, then PATH).
_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if [ -z "${POROSPH:-}" ]; then
  for _p in "$_root/build/solver/porosph" "$(command -v porosph 2>/dev/null)"; do
    if [ -n "$_p" ] && [ -x "$_p" ]; then POROSPH="$_p"; break; fi
  done
fi
if [ -z "${POROSPH:-}" ]; then
  echo "porosph not found: build it first (see README.md) or set POROSPH" >&2
  exit 2
fi
PYTHON=${PYTHON:-/usr/bin/python3}  # Debian's interpreter: it sees python3-meshio, -numpy, -matplotlib
