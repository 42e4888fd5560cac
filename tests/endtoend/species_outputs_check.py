"""Species outputs of a PoroSPH run read by independent readers: the C.<name> arrays of every VTU (meshio
and VTK agree), the species totals of history.csv (conserved), and the line probe (one block per output
time, matching the particles it interpolates)."""
import csv
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

out = sys.argv[1]
entries = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(out, "series.pvd")).getroot().iter("DataSet")]
assert [t for t, _ in entries] == [0.0, 0.05, 0.1], entries
for t, name in entries:
    path = os.path.join(out, name)
    m = meshio.read(path)
    c = m.point_data["C.tracer"].ravel()
    assert c.shape[0] == len(m.points) and np.all(np.isfinite(c)) and c.min() >= -1e-12 and c.max() <= 1 + 1e-12
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    assert np.array_equal(vtk_to_numpy(r.GetOutput().GetPointData().GetArray("C.tracer")), c)
    if t == 0:
        y = m.points[:, 1]
        assert np.all(c[(y > 0.45) & (y < 0.55)] == 1) and np.all(c[(y < 0.45) | (y > 0.55)] == 0)
last = meshio.read(os.path.join(out, entries[-1][1]))

with open(os.path.join(out, "history.csv")) as f:
    rows = list(csv.DictReader(f))
total = np.array([float(r["species_tracer"]) for r in rows])
assert abs(total[0] - 0.1 * 0.12) < 1e-12, total[0]  # C = 1 over 0.1 m x 0.12 m
assert np.max(np.abs(total - total[0])) <= 1e-12 * total[0], total

with open(os.path.join(out, "line_z.csv")) as f:
    probe = list(csv.DictReader(f))
assert list(probe[0].keys()) == ["time", "s", "x", "y", "support", "density", "C.tracer"], list(probe[0].keys())
times = sorted({float(p["time"]) for p in probe})
assert times == [0.0, 0.05, 0.1], times
final = [p for p in probe if float(p["time"]) == 0.1]
assert len(final) == 401
y = np.array([float(p["y"]) for p in final])
cp = np.array([float(p["C.tracer"]) for p in final])
support = np.array([float(p["support"]) for p in final])
assert np.all(np.abs(support - 1) < 0.01), (support.min(), support.max())  # inside the fluid everywhere
assert np.all(np.abs(np.array([float(p["density"]) for p in final]) - 1000) < 1e-6)
# against the particles: the column of particles nearest the line, interpolated along y
px, py, pc = last.points[:, 0], last.points[:, 1], last.point_data["C.tracer"].ravel()
col = np.abs(px - px[np.argmin(np.abs(px - 0.015))]) < 1e-9
order = np.argsort(py[col])
ref = np.interp(y, py[col][order], pc[col][order])
err = np.sqrt(np.sum((cp - ref) ** 2) / np.sum(ref**2))
assert err < 0.02, err  # Shepard smoothing over h = 2 dp of a profile 10 dp wide
print(f"species outputs readable by meshio and VTK: {len(entries)} frames; total conserved to "
      f"{np.max(np.abs(total - total[0])) / total[0]:.1e}; line probe vs particles {err:.2e}")
