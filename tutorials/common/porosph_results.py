"""Reading PoroSPH outputs for tutorials and checks: the .pvd series and its VTU files (through meshio)."""
import os
import xml.etree.ElementTree as ET

import meshio
import numpy as np


def series(out_dir):
    """[(time, path)] of every output listed in out_dir/series.pvd, in time order."""
    pvd = os.path.join(out_dir, "series.pvd")
    if not os.path.exists(pvd):
        raise SystemExit(f"{pvd}: not found - did the run finish?")
    root = ET.parse(pvd).getroot()
    items = [(float(d.get("timestep")), os.path.join(out_dir, d.get("file"))) for d in root.iter("DataSet")]
    return sorted(items)


class Frame:
    """One output time: points and point arrays, with masks for fluid and wall particles."""

    def __init__(self, path):
        m = meshio.read(path)
        self.points = m.points
        self.data = {k: (v.ravel() if v.ndim == 2 and v.shape[1] == 1 else v) for k, v in m.point_data.items()}
        self.fluid = self.data["kind"] == 0
        self.wall = self.data["kind"] == 1

    def __getitem__(self, name):
        return self.data[name]


def relative_l2(values, reference):
    return float(np.sqrt(np.sum((values - reference) ** 2) / np.sum(reference ** 2)))
