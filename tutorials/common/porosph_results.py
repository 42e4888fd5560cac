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


def history(out_dir):
    """history.csv as a dict of numpy columns."""
    return read_csv_columns(os.path.join(out_dir, "history.csv"))


def read_csv_columns(path):
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, deletechars="")
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def line_probe(out_dir, name):
    """A [[output.line]] probe as {time: {column: values}}, one entry per output time."""
    cols = read_csv_columns(os.path.join(out_dir, f"line_{name}.csv"))
    out = {}
    for t in np.unique(cols["time"]):
        sel = cols["time"] == t
        out[float(t)] = {k: v[sel] for k, v in cols.items()}
    return out
