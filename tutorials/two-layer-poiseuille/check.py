"""Compares the two-layer channel run with the Bird-Stewart-Lightfoot steady profile: prints the relative
L2 error of u_x(y) at the last output (and the approach to it at earlier ones), plots the profiles, and
exits non-zero when the steady error exceeds the tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, relative_l2, series  # noqa: E402
from two_layer import two_layer  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out_dir")
    ap.add_argument("--png", required=True)
    ap.add_argument("--L", type=float, default=1e-3)
    ap.add_argument("--G", type=float, default=0.1, help="-dp/dx [Pa/m]")
    ap.add_argument("--mu1", type=float, default=1000 * 2e-6)
    ap.add_argument("--mu2", type=float, default=500 * 1e-6)
    ap.add_argument("--tolerance", type=float, default=0.01)
    a = ap.parse_args()

    frames = series(a.out_dir)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ys = np.linspace(0, a.L, 401)
    print("two-layer Poiseuille: relative L2 error of u_x(y) against the steady BSL profile")
    print(f"{'t [s]':>10} {'error':>10}")
    err = None
    for k, (t, path) in enumerate(frames):
        if t <= 0:
            continue
        fr = Frame(path)
        y = fr.points[fr.fluid, 1]
        u = fr["velocity"][fr.fluid, 0]
        err = relative_l2(u, two_layer(y, a.G, a.mu1, a.mu2, a.L))
        print(f"{t:10.4g} {err:10.3e}")
        rows = np.round(y / (a.L * 1e-6)).astype(np.int64)
        yy = np.array([y[rows == r].mean() for r in np.unique(rows)])
        uy = np.array([u[rows == r].mean() for r in np.unique(rows)])
        ax.plot(uy, yy / a.L, "o", ms=3, color=f"C{k % 10}", label=f"SPH t = {t:g} s")
    ax.plot(two_layer(ys, a.G, a.mu1, a.mu2, a.L), ys / a.L, "k-", lw=1.2, label="BSL steady profile")
    ax.axhline(0.5, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("u_x [m/s]")
    ax.set_ylabel("y / L")
    ax.set_title("Two-layer Poiseuille (rho 1000/500, nu 2e-6/1e-6)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"steady-state error {err:.3e} (tolerance {a.tolerance:g}); plot: {os.path.abspath(a.png)}")
    return 0 if err is not None and err <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
