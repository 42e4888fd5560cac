"""The seed's case S3: the top of a rising bubble against Batchelor's (1967) z(t) = z_s + U t,
U = 0.5 sqrt(g (rho1 - rho2)/rho1 R). The bubble starts at rest, so the rise velocity of the top is
measured as the slope of z_top(t) once the bubble has risen R/2 and until its top is within 2R of the
lid; prints it and the position error of z_s + U t, plots z_top(t) and the bubble at a few times, and
exits non-zero when the rise velocity differs from U by more than the tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, series  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out_dir")
    ap.add_argument("--dp", type=float, required=True)
    ap.add_argument("--R", type=float, default=0.1)
    ap.add_argument("--rho1", type=float, default=1000.0)
    ap.add_argument("--rho2", type=float, default=500.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--lid", type=float, default=1.2)
    ap.add_argument("--png", default="batchelor.png")
    ap.add_argument("--tolerance", type=float, default=0.10, help="largest relative error of the rise velocity")
    a = ap.parse_args()

    U = 0.5 * np.sqrt(a.g * (a.rho1 - a.rho2) / a.rho1 * a.R)
    t, z, shapes = [], [], []
    for time, path in series(a.out_dir):
        fr = Frame(path)
        b = fr.fluid & (fr["phase"] == 1)
        t.append(time)
        z.append(fr.points[b, 1].max() + 0.5 * a.dp)
        shapes.append((time, fr.points[b, 0], fr.points[b, 1]))
    t, z = np.array(t), np.array(z)
    zs = z[0]
    window = (z - zs > 0.5 * a.R) & (z < a.lid - 2 * a.R)
    slope, intercept = np.polyfit(t[window], z[window], 1)
    t_end = t[window][-1]
    z_batch = zs + U * t
    print("rising bubble (seed case S3) against Batchelor 1967")
    print(f"  U = 0.5 sqrt(g (rho1-rho2)/rho1 R) = {U:.4f} m/s")
    print(f"  rise velocity of the top over t in [{t[window][0]:.2f}, {t_end:.2f}] s: {slope:.4f} m/s "
          f"(error {slope / U - 1:+.1%})")
    print(f"  top at t = {t_end:.2f} s: {z[window][-1]:.4f} m, z_s + U t = {zs + U * t_end:.4f} m "
          f"(the bubble starts at rest: it lags by {zs + U * t_end - z[window][-1]:.4f} m)")

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    ax[0].plot(t, z, "-", label="SPH: top of the bubble")
    ax[0].plot(t, z_batch, "k--", label="Batchelor: z_s + U t")
    ax[0].plot(t[window], slope * t[window] + intercept, "C1:", label=f"fit, slope {slope:.3f} m/s")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("z [m]")
    ax[0].set_ylim(zs - 0.05, a.lid)
    ax[0].legend()
    for k in np.linspace(0, len(shapes) - 1, 5).astype(int):
        time, bx, by = shapes[k]
        ax[1].plot(bx, by, ".", ms=1, label=f"t = {time:.2f} s")
    ax[1].set_aspect("equal")
    ax[1].set_ylim(0, a.lid)
    ax[1].legend(fontsize=7, markerscale=8)
    ax[1].set_title("bubble particles")
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"  plot: {os.path.abspath(a.png)}")
    return 0 if abs(slope / U - 1) <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
