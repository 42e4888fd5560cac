"""Hysing et al. 2009 test case 1: the bubble's centroid and rise velocity (mass-weighted means over the
bubble's particles) against the benchmark. Prints the centroid at t = 3 and the largest rise velocity
with their errors against the benchmark values (1.0813; 0.2417 at t = 0.921), plots both curves, and
exits non-zero when the centroid error exceeds the tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, series  # noqa: E402

# Benchmark curves of Hysing et al. 2009 (figures of test case 1), as digitised in the Lethe examples
# (chaos-polymtl/lethe, examples/multiphysics/rising-bubble); the table values are exact.
REF_T_Y = [0.24476, 0.49894, 0.75132, 0.99538, 1.2466, 1.49797, 1.75014, 1.99467, 2.24561, 2.49821, 2.74912]
REF_Y = [0.514646, 0.554469, 0.608872, 0.670196, 0.728744, 0.785978, 0.838403, 0.888369, 0.936482, 0.984353, 1.032372]
REF_T_V = [0.24535, 0.49537, 0.74679, 0.99191, 1.2424, 1.49542, 1.74728, 1.99275, 2.24447, 2.49706, 2.74796]
REF_V = [0.114461, 0.196094, 0.23631, 0.241153, 0.231292, 0.218334, 0.206795, 0.197974, 0.193075, 0.191356, 0.192096]
Y3, VMAX, T_VMAX = 1.0813, 0.2417, 0.921


def bubble_curves(out_dir, phase=1):
    t, y, v, shapes = [], [], [], []
    for time, path in series(out_dir):
        fr = Frame(path)
        b = fr.fluid & (fr["phase"] == phase)
        m = fr["mass"][b]
        t.append(time)
        y.append(np.sum(m * fr.points[b, 1]) / m.sum())
        v.append(np.sum(m * fr["velocity"][b, 1]) / m.sum())
        shapes.append((time, fr.points[b, 0], fr.points[b, 1]))
    return np.array(t), np.array(y), np.array(v), shapes


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out_dir")
    ap.add_argument("--png", default="hysing.png")
    ap.add_argument("--tolerance", type=float, default=0.05, help="largest relative centroid error at t = 3")
    a = ap.parse_args()
    t, y, v, shapes = bubble_curves(a.out_dir)
    y3 = float(np.interp(3.0, t, y))
    k = int(np.argmax(v))
    print("Hysing et al. 2009, test case 1")
    print(f"  centroid at t = 3: {y3:.4f} (benchmark {Y3}, error {y3 / Y3 - 1:+.2%})")
    print(f"  largest rise velocity: {v[k]:.4f} at t = {t[k]:.3f} (benchmark {VMAX} at t = {T_VMAX}, "
          f"error {v[k] / VMAX - 1:+.2%})")
    yr = np.interp(REF_T_Y, t, y)
    vr = np.interp(REF_T_V, t, v)
    print(f"  RMS difference from the benchmark curves: centroid {np.sqrt(np.mean((yr - REF_Y) ** 2)):.4f}, "
          f"rise velocity {np.sqrt(np.mean((vr - REF_V) ** 2)):.4f}")

    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    ax[0].plot(t, y, "-", label="SPH")
    ax[0].plot(REF_T_Y, REF_Y, "ks", ms=4, label="Hysing et al. 2009")
    ax[0].set_xlabel("t")
    ax[0].set_ylabel("centroid y")
    ax[1].plot(t, v, "-", label="SPH")
    ax[1].plot(REF_T_V, REF_V, "ks", ms=4, label="Hysing et al. 2009")
    ax[1].set_xlabel("t")
    ax[1].set_ylabel("rise velocity")
    for axis in ax[:2]:
        axis.legend()
    for time, bx, by in shapes:
        if any(abs(time - s) < 1e-9 for s in (0.0, 1.0, 2.0, 3.0)):
            ax[2].plot(bx, by, ".", ms=1.5, label=f"t = {time:g}")
    ax[2].set_aspect("equal")
    ax[2].set_xlim(0, 1)
    ax[2].set_title("bubble particles")
    ax[2].legend(fontsize=7, markerscale=6)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"  plot: {os.path.abspath(a.png)}")
    return 0 if abs(y3 / Y3 - 1) <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
