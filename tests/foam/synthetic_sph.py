"""SPH outputs made up for tests: particles on the PoroSPH lattice with analytic fields, written as an
ASCII .vtu that PoroSPH's own reader (and so sphToFoam) accepts."""

import numpy as np


def lattice(lo, hi, dp):
    """Points lo + (i + 1/2) dp inside the box [lo, hi] (2D when lo/hi have two entries)."""
    axes = [np.arange(a + 0.5 * dp, b, dp) for a, b in zip(lo, hi)]
    grid = np.meshgrid(*axes, indexing="ij")
    pts = np.stack([g.ravel() for g in grid], axis=1)
    if pts.shape[1] == 2:
        pts = np.hstack([pts, np.zeros((len(pts), 1))])
    return pts


def write_vtu(path, points, arrays):
    """arrays: name -> (n,) or (n, 3) numpy array (integers stay Int32)."""
    n = len(points)

    def data_array(name, a, comps):
        kind = "Int32" if np.issubdtype(a.dtype, np.integer) else "Float64"
        text = " ".join(repr(int(v)) if kind == "Int32" else repr(float(v)) for v in a.ravel())
        return f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{comps}" format="ascii">{text}</DataArray>\n'

    body = ['<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">\n',
            f'<UnstructuredGrid><Piece NumberOfPoints="{n}" NumberOfCells="0">\n<Points>',
            data_array("Points", np.asarray(points, dtype=float), 3), "</Points>\n<PointData>\n"]
    for name, a in arrays.items():
        a = np.asarray(a)
        body.append(data_array(name, a, 1 if a.ndim == 1 else a.shape[1]))
    body.append("</PointData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n")
    with open(path, "w") as f:
        f.write("".join(body))


def write_series(out_dir, entries):
    """series.pvd listing (time, file name) pairs."""
    items = "".join(f'    <DataSet timestep="{t!r}" file="{f}"/>\n' for t, f in entries)
    with open(f"{out_dir}/series.pvd", "w") as f:
        f.write(f'<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n{items}  </Collection>\n</VTKFile>\n')
