"""Bimolecular reaction A + B -> P: the well-mixed box (case.toml) against 1/C - 1/C0 = k t, and the
mixing front (front.toml) against a fine finite-volume solution of the same reaction-diffusion
equations. Prints the errors, writes reaction-ab.png and reaction-front.png, exits non-zero above the
tolerances."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, history, line_probe, relative_l2, series  # noqa: E402
from plots import finish, finish_panels  # noqa: E402
from transport_refs import bimolecular, reaction_diffusion_1d  # noqa: E402

K_MIXED, K_FRONT, D_FRONT = 1.0, 10.0, 1e-3


def check_mixed(out, png, tol):
    print("well mixed: relative error of 1/C_A - 1/C_A0 against k t")
    worst = 0.0
    for t, path in series(out):
        if t <= 0:
            continue
        fr = Frame(path)
        ca, cp = fr["C.A"][fr.fluid].mean(), fr["C.P"][fr.fluid].mean()
        err = abs((1 / ca - 1) - K_MIXED * t) / (K_MIXED * t)
        worst = max(worst, err)
        print(f"  t = {t:5.3g} s  1/C - 1/C0 = {1 / ca - 1:.6f} (k t = {K_MIXED * t:g}): error {err:.3e}; "
              f"C_A + C_P - 1 = {ca + cp - 1:.1e}")
    h = history(out)
    v = h["species_A"][0]  # the total at C = 1: the fluid's reference volume
    ts = np.linspace(0, h["time"][-1], 400)
    ca, cb, cp = bimolecular(ts, K_MIXED, 1.0, 1.0)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k, (n, ref) in enumerate([("A", ca), ("B", cb), ("P", cp)]):
        ax.plot(h["time"][::5], h[f"species_{n}"][::5] / v, "o", ms=2.5, color=f"C{k}", label=n)
        ax.plot(ts, ref, "-", color=f"C{k}", lw=1)
    finish(fig, ax, png, "t [s]", "C [kg/m$^3$]", "A + B -> P, k = 1: SPH (markers) vs exact (lines)")
    print(f"  largest error {worst:.3e} (tolerance {tol:g})")
    return worst <= tol


def check_front(out, png, tol, t_min):
    frames = [(t, p) for t, p in series(out) if t > 0]
    x_ref, ref = reaction_diffusion_1d(-0.5, 1.0, 2000, lambda x: (np.where(x < 0, 1.0, 0.0), np.where(x < 0, 0.0, 1.0), 0 * x),
                                       (D_FRONT,) * 3, K_FRONT, [t for t, _ in frames])
    print("mixing front: relative L2 error of C(x) against the finite-volume reference")
    probe = line_probe(out, "x")
    fig, axes = plt.subplots(1, len(frames), figsize=(3.6 * len(frames), 3.8), sharey=True)
    worst = 0.0
    for ax, (t, path) in zip(axes, frames):
        fr = Frame(path)
        x = fr.points[fr.fluid, 0]
        r = ref[min(ref, key=lambda k: abs(k - t))]
        errs = [relative_l2(fr[f"C.{n}"][fr.fluid], np.interp(x, x_ref, r[k], period=1.0)) for k, n in enumerate("ABP")]
        if t >= t_min:
            worst = max(worst, *errs)
        print(f"  t = {t:4.2g} s  A {errs[0]:.3e}  B {errs[1]:.3e}  P {errs[2]:.3e}" +
              ("" if t >= t_min else "  (P under-resolved: its peak is a few particles wide)"))
        p = probe[min(probe, key=lambda k: abs(k - t))]
        keep = np.abs(p["x"]) < 0.2
        for k, n in enumerate("ABP"):
            sel = np.abs(x_ref) < 0.2
            ax.plot(x_ref[sel], r[k][sel], "-", color=f"C{k}", lw=1)
            ax.plot(p["x"][keep][::2], p[f"C.{n}"][keep][::2], "o", ms=2.2, color=f"C{k}", label=n)
        ax.set_title(f"t = {t:g} s")
    finish_panels(fig, axes, png, "x [m]", "C [kg/m$^3$]",
                  "A + B -> P front, k = 10, D = 1e-3 m$^2$/s: SPH (markers) vs finite volumes (lines)")
    print(f"  largest error from t = {t_min:g} s {worst:.3e} (tolerance {tol:g})")
    return worst <= tol


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mixed", default="out")
    ap.add_argument("--front", default="out-front")
    a = ap.parse_args()
    ok = check_mixed(a.mixed, "reaction-ab.png", 1e-3)
    ok &= check_front(a.front, "reaction-front.png", 0.02, 0.5)
    print(f"plots: {os.path.abspath('reaction-ab.png')}, {os.path.abspath('reaction-front.png')}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
