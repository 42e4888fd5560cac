"""What the cross-checks need from an SPH case and its outputs: the physical parameters of case.toml
(with the same `--set section.key=value` overrides the run used) and the superficial velocity of each
output time.

Superficial (Darcy) velocity of an SPH output, the estimator used everywhere in foamTools:
    U_D = (1 / A) sum_fluid u_i V_i,   V_i = m_i / rho_i,   A = the domain's area (2D) or volume (3D),
that is, the fluid particles' volume-weighted mean velocity times the porosity sum_fluid V_i / A.
"""

import os
import shutil
import sys
import tomllib

import numpy as np

_common = os.path.join(os.path.dirname(__file__), "..", "..", "..", "tutorials", "common")
sys.path.insert(0, os.path.abspath(_common))
from porosph_results import Frame, series  # noqa: E402,F401 (re-exported for the drivers)
from porosph_results import history as history_columns  # noqa: E402,F401


class SphCase:
    """The physical set-up of case.toml: dimension, domain, dp, first phase's nu and rho0, gravity, species' D."""

    def __init__(self, case, overrides=()):
        path = case if case.endswith(".toml") else os.path.join(case, "case.toml")
        with open(path, "rb") as f:
            d = tomllib.load(f)
        for item in overrides:
            key, value = item.split("=", 1)
            value = tomllib.loads(f"v = {value}")["v"]
            if "." in key:
                section, name = key.split(".", 1)
                d.setdefault(section, {})[name] = value
            else:
                d[key] = value
        self.path = path
        self.dim = d.get("case", {}).get("dimension", 2)
        self.lo = np.array(d["domain"]["min"], dtype=float)
        self.hi = np.array(d["domain"]["max"], dtype=float)
        self.periodic = d["domain"].get("periodic", [])
        self.dp = float(d["particles"]["dp"])
        phase = d["phases"][0]
        self.nu = float(phase.get("nu", 0.0))
        self.rho0 = float(phase["rho0"])
        self.rho0_by_phase = [float(ph["rho0"]) for ph in d["phases"]]  # by the outputs' phase index
        # species name -> D (a per-phase table stays a dict of phase name -> D)
        self.species = {s["name"]: s.get("D", 0.0) for s in d.get("species", [])}
        g = d.get("physics", {}).get("gravity", [0.0] * self.dim)
        self.gravity = np.array(list(g) + [0.0] * (3 - len(g)), dtype=float)

    def extent(self):
        return self.hi - self.lo

    def measure(self):
        """Area (2D) or volume (3D) of the domain, solid included."""
        return float(np.prod(self.extent()))


def superficial_velocity(path, measure):
    """U_D (3-vector) and porosity of one output file."""
    fr = Frame(path)
    vol = fr["mass"][fr.fluid] / fr["density"][fr.fluid]
    u = fr["velocity"][fr.fluid]
    return (u * vol[:, None]).sum(axis=0) / measure, vol.sum() / measure


def history(out_dir, measure):
    """[(time, U_D, porosity)] of every output after t = 0."""
    return [(t, *superficial_velocity(p, measure)) for t, p in series(out_dir) if t > 0]


def latest(out_dir):
    t, path = series(out_dir)[-1]
    return t, path


def find_sph_to_foam(driver):
    """sphToFoam: $SPHTOFOAM, the build tree's, or the one on PATH; `driver` names the caller in the error."""
    build = os.path.join(os.path.dirname(__file__), "..", "..", "..", "build", "foamTools", "sphToFoam")
    for p in (os.environ.get("SPHTOFOAM"), build, shutil.which("sphToFoam")):
        if p and os.path.isfile(p) and os.access(p, os.X_OK):
            return os.path.abspath(p)
    raise SystemExit(f"{driver}: sphToFoam not found: build it (README.md) or set SPHTOFOAM")
