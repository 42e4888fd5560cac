"""Body-force-driven flow through a meshed rock: superficial (Darcy) velocity over time, permeability
k = nu U_D / g, how steady the end state is, mass conservation, and whether any fluid particle ended up
inside a grain. Writes a PNG (speed map and U_D(t)); exits non-zero when the run is not sound.

  flow_check.py --check-case CASE.toml PARTICLES_DIR      the case's domain and dp match the particles
  flow_check.py CASE.toml PARTICLES_DIR OUT_DIR --geo ROCK.geo --png FLOW.png
"""
import argparse
import json
import os
import re
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, series  # noqa: E402


def load(case_path, particles):
    with open(case_path, "rb") as f:
        case = tomllib.load(f)
    summary = json.load(open(os.path.join(particles, "summary.json")))
    return case, summary


def check_case(case, summary, case_path):
    """The case must use the lattice and domain the particles were made for."""
    problems = []
    dom = case["domain"]
    if not np.allclose(dom["min"], summary["domain"]["min"], atol=1e-12) or not np.allclose(
            dom["max"], summary["domain"]["max"], atol=1e-12):
        problems.append(f"[domain] is {dom['min']} - {dom['max']}, the particles need "
                        f"{summary['domain']['min']} - {summary['domain']['max']}")
    if sorted(dom.get("periodic", [])) != sorted(summary["domain"]["periodic"]):
        problems.append(f"periodic axes {dom.get('periodic', [])} differ from {summary['domain']['periodic']}")
    if not np.isclose(case["particles"]["dp"], summary["dp"], rtol=1e-12):
        problems.append(f"dp = {case['particles']['dp']} but the particles were made with {summary['dp']}")
    for p in problems:
        print(f"{case_path}: {p} (see particles/case-snippet.toml)", file=sys.stderr)
    return not problems


def grains_of(geo):
    """(centre x, centre y, radius) of every Disk in a generated .geo."""
    disks = re.findall(r"Disk\(\d+\) = \{([^}]*)\}", open(geo).read())
    return np.array([[float(v) for v in d.split(",")] for d in disks])[:, [0, 1, 3]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check-case", action="store_true")
    ap.add_argument("case")
    ap.add_argument("particles")
    ap.add_argument("out_dir", nargs="?")
    ap.add_argument("--geo")
    ap.add_argument("--png")
    a = ap.parse_args()
    case, summary = load(a.case, a.particles)
    if not check_case(case, summary, a.case):
        sys.exit(1)
    if a.check_case:
        print(f"{a.case}: domain, periodic axes and dp match {a.particles}/summary.json")
        return
    if not a.out_dir:
        ap.error("OUT_DIR is needed (or --check-case)")

    dp = summary["dp"]
    lo, hi = np.array(summary["model_box"]["min"]), np.array(summary["model_box"]["max"])
    area = np.prod(hi - lo)
    nu = case["phases"][0]["nu"]
    g = case["physics"]["gravity"][0]
    times, ud = [], []
    for t, path in series(a.out_dir):
        fr = Frame(path)
        times.append(t)
        ud.append(fr["velocity"][fr.fluid, 0].sum() * dp ** 2 / area)  # superficial velocity
    times, ud = np.array(times), np.array(ud)
    last = Frame(series(a.out_dir)[-1][1])
    k = nu * ud[-1] / g
    steady = abs(ud[-1] - ud[-2]) / abs(ud[-1]) if len(ud) > 1 and ud[-1] != 0 else float("nan")

    history = np.genfromtxt(os.path.join(a.out_dir, "history.csv"), delimiter=",", names=True)
    mass = history[[n for n in history.dtype.names if n.startswith("mass_")][0]]
    mass_drift = abs(mass[-1] - mass[0]) / mass[0]

    inside, deepest = 0, 0.0  # fluid particles inside a grain, and how far in (a leak is > dp / 2)
    if a.geo:
        grains = grains_of(a.geo)
        pts = last.points[last.fluid, :2]
        period = hi - lo
        pts = lo + np.mod(pts - lo, period)  # positions wrapped into the periodic box
        for cx, cy, r in grains:
            d = pts - [cx, cy]
            d -= period * np.round(d / period)
            depth = r - np.hypot(d[:, 0], d[:, 1])
            inside += int(np.sum(depth > 0))
            deepest = max(deepest, float(depth.max()))

    print(f"porous rock: {summary['fluid']['count']} fluid + {sum(w['count'] for w in summary['walls'])} wall "
          f"particles, porosity {summary['porosity']['sampled']:.4f} (geometry {summary['porosity']['geometry']:.4f})")
    print(f"{'t [s]':>8} {'U_D [m/s]':>12}")
    for t, u in zip(times, ud):
        print(f"{t:8.3f} {u:12.4e}")
    print(f"permeability  k = nu U_D / g = {k:.4e} m^2  (k / dp^2 = {k / dp ** 2:.3f})")
    print(f"steadiness    |U_D(end) - U_D(previous output)| / U_D = {steady:.2e}")
    print(f"mass          relative change {mass_drift:.2e}")
    print(f"walls         fluid particles inside a grain at the end: {inside} of {int(last.fluid.sum())}, "
          f"the deepest {max(deepest, 0.0) / dp:.3f} dp in")

    if a.png:
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.2), gridspec_kw={"width_ratios": [2.2, 1]})
        speed = np.linalg.norm(last["velocity"][:, :2], axis=1)
        s = ax.scatter(last.points[last.fluid, 0], last.points[last.fluid, 1], c=speed[last.fluid], s=4,
                       marker="s", cmap="viridis", lw=0)
        ax.scatter(last.points[last.wall, 0], last.points[last.wall, 1], c="0.6", s=4, marker="s", lw=0)
        fig.colorbar(s, ax=ax, label="speed [m/s]")
        ax.set_aspect("equal")
        ax.set_title(f"t = {times[-1]:g} s, body force {g:g} m/s$^2$ along x")
        bx.plot(times, ud, "o-")
        bx.set_xlabel("t [s]")
        bx.set_ylabel("superficial velocity $U_D$ [m/s]")
        bx.set_title(f"k = {k:.3e} m$^2$")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"plot: {os.path.abspath(a.png)}")

    ok = np.all(np.isfinite(ud)) and ud[-1] > 0 and mass_drift < 1e-6 and deepest < 0.5 * dp
    if not ok:
        print("porous rock: FAILED (no positive finite flow, mass not conserved, or fluid leaked into a grain)",
              file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
