"""V4 slab diffusion and diffusion across two media: prints the relative L2 error of C against the exact
solutions at every output time and the drift of the species total, writes slab.png and two-media.png,
and exits non-zero when an error exceeds its tolerance."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from porosph_results import Frame, history, line_probe, relative_l2, series  # noqa: E402
from plots import finish  # noqa: E402
from transport_refs import slab, two_media  # noqa: E402

D, Z1, Z2 = 0.01, 0.45, 0.55
D_FAST, D_SLOW = 0.01, 0.0025


def conservation(out):
    amount = history(out)["species_tracer"]
    drift = float(np.max(np.abs(amount - amount[0])) / amount[0])
    print(f"  species total: {amount[0]:.17g} at t = 0, largest relative drift {drift:.2e}")
    return drift


def check_slab(out, png):
    print("slab (V4): relative L2 error of C(z) against the erf solution")
    worst = 0.0
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    zs = np.linspace(0, 1, 1001)
    probe = line_probe(out, "z")
    for i, (t, path) in enumerate(series(out)):
        fr = Frame(path)
        z, c = fr.points[fr.fluid, 1], fr["C.tracer"][fr.fluid]
        colour = f"C{i % 10}"
        if t > 0:
            err = relative_l2(c, slab(z, t, D, Z1, Z2, L=1.0))
            worst = max(worst, err)
            print(f"  t = {t:6.3g} s  error {err:.3e}")
            ax.plot(zs, slab(zs, t, D, Z1, Z2, L=1.0), "-", color=colour, lw=1)
        p = probe[min(probe, key=lambda k: abs(k - t))]
        ax.plot(p["y"][::4], p["C.tracer"][::4], "o", ms=2.5, color=colour, label=f"t = {t:g} s")
    ax.set_xlim(0.2, 0.8)
    finish(fig, ax, png, "z [m]", "C [kg/m$^3$]", "Slab diffusion, D = 0.01 m$^2$/s: SPH (markers) vs exact (lines)")
    return worst


def check_two_media(out, png):
    print("two media (D = 0.01 | 0.0025 m^2/s): relative L2 error of C(x), |x| < 0.4 m, against Crank's solution")
    worst = 0.0
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    xs = np.linspace(-0.4, 0.4, 801)
    probe = line_probe(out, "x")
    for i, (t, path) in enumerate(series(out)):
        if t <= 0:
            continue
        fr = Frame(path)
        x, c = fr.points[fr.fluid, 0], fr["C.tracer"][fr.fluid]
        sel = np.abs(x) < 0.4
        err = relative_l2(c[sel], two_media(x[sel], t, D_FAST, D_SLOW))
        worst = max(worst, err)
        print(f"  t = {t:6.3g} s  error {err:.3e}  largest |C - C_exact| {np.max(np.abs(c[sel] - two_media(x[sel], t, D_FAST, D_SLOW))):.3e}")
        colour = f"C{i % 10}"
        ax.plot(xs, two_media(xs, t, D_FAST, D_SLOW), "-", color=colour, lw=1)
        p = probe[min(probe, key=lambda k: abs(k - t))]
        keep = np.abs(p["x"]) < 0.4
        ax.plot(p["x"][keep][::3], p["C.tracer"][keep][::3], "o", ms=2.5, color=colour, label=f"t = {t:g} s")
    ax.axvline(0, color="0.6", lw=0.8)
    ax.axhline(np.sqrt(D_FAST) / (np.sqrt(D_FAST) + np.sqrt(D_SLOW)), color="0.6", lw=0.8, ls=":")
    finish(fig, ax, png, "x [m]", "C [kg/m$^3$]", "Two media: SPH (markers) vs exact (lines); interface C = 2/3")
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--slab", default="out")
    ap.add_argument("--two-media", default="out-two-media")
    ap.add_argument("--tolerance", type=float, default=0.02, help="slab: largest relative L2 error")
    ap.add_argument("--two-media-tolerance", type=float, default=0.03)
    ap.add_argument("--conservation", type=float, default=1e-5, help="largest relative drift of the species total")
    a = ap.parse_args()
    ok = True
    e = check_slab(a.slab, "slab.png")
    ok &= e <= a.tolerance and conservation(a.slab) <= a.conservation
    e2 = check_two_media(a.two_media, "two-media.png")
    ok &= e2 <= a.two_media_tolerance and conservation(a.two_media) <= a.conservation
    print(f"largest errors: slab {e:.3e} (tolerance {a.tolerance:g}), two media {e2:.3e} "
          f"(tolerance {a.two_media_tolerance:g}); plots: {os.path.abspath('slab.png')}, {os.path.abspath('two-media.png')}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
