"""Compares a channel-flow run (Poiseuille or Couette) with its analytic series: prints the relative L2
error of the velocity profile at every output time, writes the profile plot, and exits non-zero when an
error exceeds the tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from channel_flows import couette, poiseuille  # noqa: E402
from porosph_results import Frame, relative_l2, series  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("flow", choices=["poiseuille", "couette"])
    ap.add_argument("out_dir")
    ap.add_argument("--png", required=True)
    ap.add_argument("--L", type=float, default=1e-3)
    ap.add_argument("--nu", type=float, default=1e-6)
    ap.add_argument("--F", type=float, default=1e-4, help="body force (Poiseuille)")
    ap.add_argument("--V0", type=float, default=1e-4, help="plate velocity (Couette)")
    ap.add_argument("--tolerance", type=float, default=0.01, help="largest relative L2 error accepted")
    a = ap.parse_args()

    def exact(y, t):
        if a.flow == "poiseuille":
            return poiseuille(y, t, a.F, a.nu, a.L)
        return couette(y, t, a.V0, a.nu, a.L)

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    worst = 0.0
    print(f"{a.flow}: relative L2 error of u_x(y) against the analytic series")
    print(f"{'t [s]':>10} {'error':>10}")
    ys = np.linspace(0, a.L, 201)
    for i, (t, path) in enumerate(series(a.out_dir)):
        if t <= 0:
            continue
        fr = Frame(path)
        y = fr.points[fr.fluid, 1]
        u = fr["velocity"][fr.fluid, 0]
        err = relative_l2(u, exact(y, t))
        worst = max(worst, err)
        print(f"{t:10.4g} {err:10.3e}")
        colour = f"C{i % 10}"
        # one marker per particle row: the mean over the periodic direction
        rows = np.round(y / (a.L * 1e-6)).astype(np.int64)
        uy = np.array([u[rows == r].mean() for r in np.unique(rows)])
        yy = np.array([y[rows == r].mean() for r in np.unique(rows)])
        ax.plot(uy, yy / a.L, "o", ms=3, color=colour, label=f"SPH t = {t:g} s")
        ax.plot(exact(ys, t), ys / a.L, "-", color=colour, lw=1)
    ax.set_xlabel("u_x [m/s]")
    ax.set_ylabel("y / L")
    ax.set_title(f"{a.flow.capitalize()} start-up: SPH (markers) vs series (lines)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"largest error {worst:.3e} (tolerance {a.tolerance:g}); plot: {os.path.abspath(a.png)}")
    return 0 if worst <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
