#!/usr/bin/env bash
# A case forced to blow up (fixed dt far above the stability limit) stops with exit code 4, a message
# naming the step, time and particle, keeps the outputs already written, and leaves a readable
# failure.vtu.
set -u
porosph="$1"
python="$2"
case_dir="$(cd "$(dirname "$0")/../../tutorials/couette" && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$porosph" run "$case_dir" --set particles.dp=5e-5 --set time.dt=2e-4 --set time.end=0.1 --output "$tmp/out" \
  >"$tmp/msg" 2>&1
code=$?
cat "$tmp/msg"
[ "$code" = 4 ] || { echo "FAIL: exit $code, expected 4"; exit 1; }
grep -qE "simulation failed: .* at step [0-9]+, t = [0-9.e-]+ \(particle id [0-9]+ at x = " "$tmp/msg" ||
  { echo "FAIL: message lacks step, time and particle"; exit 1; }
"$python" - "$tmp/out" <<'PY'
import sys, meshio, xml.etree.ElementTree as ET, os
out = sys.argv[1]
m = meshio.read(os.path.join(out, "failure.vtu"))
assert len(m.points) > 0 and "velocity" in m.point_data
for d in ET.parse(os.path.join(out, "series.pvd")).getroot().iter("DataSet"):
    meshio.read(os.path.join(out, d.get("file")))   # every listed output is complete
print("failure.vtu readable with", len(m.points), "particles; earlier outputs intact")
PY
