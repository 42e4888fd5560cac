"""Opens a PoroSPH output folder with two independent readers (meshio and VTK's XML reader) and checks the
series file, the arrays and their values."""
import csv
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

out = sys.argv[1]
pvd = ET.parse(os.path.join(out, "series.pvd")).getroot()
entries = [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]
assert [t for t, _ in entries] == [0.0, 0.005, 0.01], entries

expected = {"velocity": 3, "density": 1, "pressure": 1, "mass": 1, "phase": 1, "kind": 1, "group": 1, "id": 1}
for t, name in entries:
    path = os.path.join(out, name)
    m = meshio.read(path)
    n = len(m.points)
    assert n > 0
    for k, comps in expected.items():
        a = m.point_data[k]
        assert a.shape[0] == n and (a.shape[1] if a.ndim == 2 else 1) == comps, (k, a.shape)
    assert m.cells[0].type == "vertex" and len(m.cells[0].data) == n
    kind = m.point_data["kind"].ravel()
    assert set(np.unique(kind)) == {0, 1}
    ids = m.point_data["id"].ravel()
    assert np.array_equal(np.sort(ids), np.arange(n)), "ids are a permutation"
    rho = m.point_data["density"].ravel()
    assert np.all(np.isfinite(rho)) and np.all(np.abs(rho - 1000) < 1), (rho.min(), rho.max())

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    assert g.GetNumberOfPoints() == n and g.GetNumberOfCells() == n
    pts = vtk_to_numpy(g.GetPoints().GetData())
    assert np.array_equal(pts, m.points)
    vel = vtk_to_numpy(g.GetPointData().GetArray("velocity"))
    assert np.array_equal(vel, m.point_data["velocity"])

with open(os.path.join(out, "history.csv")) as f:
    rows = list(csv.DictReader(f))
assert rows[0]["time"] == "0" and float(rows[-1]["time"]) == 0.01, (rows[0]["time"], rows[-1]["time"])
masses = [float(r["mass_water"]) for r in rows]
assert max(masses) - min(masses) <= 1e-12 * masses[0]
print(f"outputs readable by meshio and VTK: {len(entries)} frames, {n} particles, {len(rows)} history rows")
