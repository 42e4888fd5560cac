"""V6 (and S6) miscible mixing: prints, for each run, the mean density of the mixture against the
volume-weighted mean (the seed's 972.8 kg/m^3 in 2D and 996 kg/m^3 in 3D, and the same mean over the
particle lattice), how well mixed it is, and the drift of the total mass; writes miscible-mixing.png
(the 2D disc), miscible-rising.png (S6) and miscible-sphere3d.png; exits non-zero above the tolerances."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from plots import finish  # noqa: E402
from porosph_results import Frame, history, series  # noqa: E402

RHO_WATER, RHO_LIGHT = 1000.0, 800.0
SEED = {"2D": (0.015708 * 800 + 0.1 * 1000) / 0.115708, "3D": (0.0010472 * 800 + 0.05 * 1000) / 0.0510472}


def reference_density(fr):
    """rho0 of each fluid particle from its volume fraction of light fluid (physics/miscibility.hpp)."""
    return RHO_WATER + (RHO_LIGHT - RHO_WATER) * fr["C.light"][fr.fluid]


def check_run(out, label, seed, tol_mean, tol_mass):
    frames = series(out)
    first, last = Frame(frames[0][1]), Frame(frames[-1][1])
    m0 = first["mass"][first.fluid]
    v0 = m0 / reference_density(first)  # reference volumes: constant per particle
    lattice = m0.sum() / v0.sum()  # the volume-weighted mean of the particles as laid out
    m, rho, rho0 = last["mass"][last.fluid], last["density"][last.fluid], reference_density(last)
    mixed = m.sum() / (m / rho0).sum()  # the mixture's mean reference density
    mean_rho = m.sum() / (m / rho).sum()  # mean density, compression included
    mass = history(out)["mass_water"]
    drift = float(np.max(np.abs(mass - mass[0])) / mass[0])
    err = abs(mixed - seed) / seed
    print(f"{label}: t = {frames[-1][0]:g} s")
    print(f"  mean reference density {mixed:.4f} kg/m^3 (seed {seed:.1f}: {100 * err:.3f} %; lattice mean {lattice:.4f})")
    print(f"  mean density {mean_rho:.4f} kg/m^3, rho0 spread {rho0.min():.3f} .. {rho0.max():.3f} (unmixed: 800 .. 1000)")
    print(f"  total mass {mass[0]:.17g} kg, largest relative drift {drift:.2e}")
    return err <= tol_mean and drift <= tol_mass


def snapshots(out, png, title):
    frames = series(out)
    fig, axes = plt.subplots(1, len(frames), figsize=(2.6 * len(frames) + 1.2, 3.0))
    for ax, (t, path) in zip(axes, frames):
        fr = Frame(path)
        p = fr.points
        ax.scatter(p[fr.wall, 0], p[fr.wall, 1], s=2, c="0.6", marker="s")
        sc = ax.scatter(p[fr.fluid, 0], p[fr.fluid, 1], s=4, c=reference_density(fr), cmap="viridis", vmin=800, vmax=1000,
                        marker="s")
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g} s", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.colorbar(sc, ax=list(axes), shrink=0.8, label="reference density [kg/m$^3$]")
    fig.suptitle(title)
    fig.savefig(png, dpi=110)


def profile_3d(out, png):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for i, (t, path) in enumerate(series(out)):
        fr = Frame(path)
        p = fr.points[fr.fluid]
        sel = (np.abs(p[:, 1] - 0.19) < 0.011) & (np.abs(p[:, 2] - 0.21) < 0.011)  # the row through the centre
        order = np.argsort(p[sel, 0])
        ax.plot(p[sel, 0][order], reference_density(fr)[sel][order], "o-", ms=3, lw=0.8, label=f"t = {t:g} s")
    ax.axhline(SEED["3D"], color="0.5", ls=":", lw=1, label="seed's 996 kg/m$^3$")
    finish(fig, ax, png, "x [m]", "reference density [kg/m$^3$]", "3D sphere of 800 in 1000 mixing (row through the centre)")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--disc", default="out")
    ap.add_argument("--sphere", default="out-sphere3d")
    ap.add_argument("--rising", default="out-rising")
    ap.add_argument("--tolerance", type=float, default=0.005, help="mean density against the seed's")
    ap.add_argument("--mass-tolerance", type=float, default=1e-5, help="relative drift of the total mass")
    a = ap.parse_args()
    ok = True
    runs = [(a.disc, "2D disc (V6)", SEED["2D"]), (a.sphere, "3D sphere (V6)", SEED["3D"]),
            (a.rising, "2D disc rising under gravity (S6)", SEED["2D"])]
    for out, label, seed in runs:
        if os.path.exists(os.path.join(out, "series.pvd")):
            ok &= check_run(out, label, seed, a.tolerance, a.mass_tolerance)
    snapshots(a.disc, "miscible-mixing.png", "V6: disc of 800 in 1000 mixing by diffusion (D = 0.01 m$^2$/s)")
    if os.path.exists(os.path.join(a.rising, "series.pvd")):
        snapshots(a.rising, "miscible-rising.png", "S6: light disc rising and mixing (g = -9.8 m/s$^2$)")
    if os.path.exists(os.path.join(a.sphere, "series.pvd")):
        profile_3d(a.sphere, "miscible-sphere3d.png")
    print("plots: " + ", ".join(os.path.abspath(p) for p in ["miscible-mixing.png", "miscible-rising.png",
                                                             "miscible-sphere3d.png"] if os.path.exists(p)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
