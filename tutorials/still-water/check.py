"""Still water: prints, for Fourtakas' and Molteni's density diffusion, the relative L2 error of the pressure
against rho0 g (H - y) and the rise of the free surface at every output time, writes pressure.png (p against
depth at the end) and drift.png (both measures over time), and exits non-zero when Fourtakas' run at the end
is off by more than its tolerance."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, relative_l2, series  # noqa: E402
from plots import finish, finish_panels  # noqa: E402

RHO0, G, H, DP = 1000.0, 9.81, 0.2, 0.005
# Fourtakas at 40 particles per depth: 2.4 % (the SPH equilibrium against the Adami walls, the same with
# no density diffusion at all) and 0.02 dp.
PRESSURE_TOL, SURFACE_TOL = 0.03, 0.06
RUNS = [("Fourtakas", "out"), ("Molteni", "out-molteni")]


def measure(out):
    """[(t, pressure error, surface rise in dp)] and the last frame's (depth, p)."""
    rows, top0, last = [], None, None
    for t, path in series(out):
        fr = Frame(path)
        y, p = fr.points[fr.fluid, 1], fr["pressure"][fr.fluid]
        top0 = y.max() if top0 is None else top0
        rows.append((t, relative_l2(p, RHO0 * G * (H - y)), (y.max() - top0) / DP))
        last = (H - y, p)
    return rows, last


def main():
    results = {}
    for name, out in RUNS:
        rows, last = measure(out)
        results[name] = (rows, last)
        print(f"{name}: relative L2 error of p against rho0 g (H - y), rise of the free surface")
        for t, err, rise in rows:
            if t > 0:
                print(f"  t = {t:5.2f} s  error {err:.3e}  surface {rise:+.3f} dp")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for i, (name, _) in enumerate(RUNS):
        depth, p = results[name][1]
        ax.plot(depth, p / 1000, "o", ms=1.5, color=f"C{i}", label=f"{name}, t = {results[name][0][-1][0]:g} s")
    d = np.linspace(0, H, 101)
    ax.plot(d, RHO0 * G * d / 1000, "k-", lw=1, label="rho0 g (H - y)")
    finish(fig, ax, "pressure.png", "depth H - y [m]", "p [kPa]", "Still water: pressure against depth")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, (name, _) in enumerate(RUNS):
        rows = np.array(results[name][0][1:])
        axes[0].plot(rows[:, 0], rows[:, 1], "o-", ms=3, color=f"C{i}", label=name)
        axes[1].plot(rows[:, 0], rows[:, 2], "o-", ms=3, color=f"C{i}", label=name)
    axes[0].set_title("relative L2 error of p")
    axes[1].set_title("rise of the free surface [dp]")
    finish_panels(fig, axes, "drift.png", "t [s]", "", "Still water: Fourtakas' and Molteni's density diffusion")
    print(f"plots: {os.path.abspath('pressure.png')}, {os.path.abspath('drift.png')}")
    _, err, rise = results["Fourtakas"][0][-1]
    if err > PRESSURE_TOL or abs(rise) > SURFACE_TOL:
        print(f"FAIL: Fourtakas' run ends {err:.3e} from hydrostatic (tolerance {PRESSURE_TOL}) with its surface "
              f"{rise:+.3f} dp off (tolerance {SURFACE_TOL})")
        return 1
    print(f"OK: Fourtakas' run ends within {PRESSURE_TOL:g} of hydrostatic and {SURFACE_TOL:g} dp of its surface")
    return 0


if __name__ == "__main__":
    sys.exit(main())
