"""Two-phase dam break: the water front against Martin & Moyce 1952 (n^2 = 2), and the phases at several
times. Prints the front Z = x/a at every output against the experiment (T = t sqrt(2 g/a)) and the RMS
difference over the experiment's range, writes front.png and phases.png, and exits non-zero when the
RMS difference exceeds the tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, series  # noqa: E402

# Martin & Moyce 1952, Phil. Trans. R. Soc. A 244, 312, figure 3, n^2 = 2, a = 2.25 in: (T, Z) as
# digitised in PySPH's pysph/examples/db_exp_data.py.
MARTIN_MOYCE = np.array([
    [0.832, 1.217], [1.219, 1.474], [1.997, 2.292], [2.547, 2.995], [3.345, 4.134], [4.034, 4.944],
    [4.418, 5.881], [5.091, 6.980], [5.685, 7.945], [6.306, 8.966], [6.822, 9.986], [7.439, 10.963],
])


PHASE_COLOURS = ListedColormap(["#1f5fbf", "#f2a0a0", "#707070"])  # water, air, wall


def front(fr, dp):
    """Leading edge of the water along the floor: the largest x of water particles within 3 dp of it,
    plus half a spacing (a particle stands for a cell of width dp)."""
    w = fr.fluid & (fr["phase"] == 0)
    x, y = fr.points[w, 0], fr.points[w, 1]
    return x[y < 3 * dp].max() + 0.5 * dp


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out_dir")
    ap.add_argument("--a", type=float, default=0.1, help="column width [m]")
    ap.add_argument("--dp", type=float, required=True)
    ap.add_argument("--tank", type=float, default=0.5, help="tank length [m]: the front is compared until it nears the end")
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--tolerance", type=float, default=0.10, help="largest RMS difference in Z, relative to the mean Z")
    ap.add_argument("--png", default="front.png")
    ap.add_argument("--phases", default="phases.png")
    a = ap.parse_args()

    frames = series(a.out_dir)
    T, Z = [], []
    for t, path in frames:
        fr = Frame(path)
        T.append(t * np.sqrt(2 * a.g / a.a))
        Z.append(front(fr, a.dp) / a.a)
    T, Z = np.array(T), np.array(Z)
    # compare while the front is well before the far wall
    usable = Z < 0.9 * a.tank / a.a
    lo, hi = MARTIN_MOYCE[0, 0], min(T[usable].max(), MARTIN_MOYCE[-1, 0])
    sel = (T >= lo) & (T <= hi) & usable
    z_exp = np.interp(T[sel], MARTIN_MOYCE[:, 0], MARTIN_MOYCE[:, 1])
    rms = float(np.sqrt(np.mean((Z[sel] - z_exp) ** 2)))
    print("two-phase dam break: water front Z = x/a against Martin & Moyce (n^2 = 2)")
    print(f"{'T':>6} {'Z (SPH)':>9} {'Z (exp)':>9}")
    for tt, zz, ze in zip(T[sel], Z[sel], z_exp):
        print(f"{tt:6.2f} {zz:9.3f} {ze:9.3f}")
    print(f"RMS difference over T in [{lo:.2f}, {hi:.2f}]: {rms:.3f} (relative to the mean Z: "
          f"{rms / np.mean(z_exp):.1%}; tolerance {a.tolerance:g})")

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot(T, Z, "-", color="C0", label="SPH, water/air 1000:1")
    ax.plot(MARTIN_MOYCE[:, 0], MARTIN_MOYCE[:, 1], "ks", ms=5, label="Martin & Moyce 1952, n$^2$ = 2")
    ax.set_xlim(0, T.max())
    ax.set_ylim(0.8, max(Z.max(), 2) * 1.05)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x/a")
    ax.legend()
    ax.set_title("Dam-break front")
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)

    picks = [frames[int(k)] for k in np.linspace(0, len(frames) - 1, 6)]
    fig, axes = plt.subplots(3, 2, figsize=(10, 9))
    for ax, (t, path) in zip(axes.ravel(), picks):
        fr = Frame(path)
        colour = np.where(fr.wall, 2, fr["phase"])
        ax.scatter(fr.points[:, 0], fr.points[:, 1], c=colour, s=1.5, cmap=PHASE_COLOURS, vmin=0, vmax=2,
                   linewidths=0)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3f} s (T = {t * np.sqrt(2 * a.g / a.a):.2f})", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("Water (blue), air (red), walls (grey)")
    fig.tight_layout()
    fig.savefig(a.phases, dpi=110)
    print(f"plots: {os.path.abspath(a.png)}, {os.path.abspath(a.phases)}")
    return 0 if rms / np.mean(z_exp) <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
