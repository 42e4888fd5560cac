"""V5 decay and decay chain: the well-mixed chain (case.toml) against C0 exp(-lambda t) and the Bateman
solution, and the diffusing chain (slab.toml) against its exact Fourier-Bateman solution. Prints the
errors, writes decay-chain.png and decay-chain-slab.png, exits non-zero above the tolerances."""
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
from transport_refs import bateman, chain_on_slab  # noqa: E402

NAMES = ["nuclide1", "nuclide2", "nuclide3"]
LAMBDA_MIXED = [0.1, 0.01, 0.001]  # case.toml (the seed's S5 constants)
LAMBDA_SLAB, D_SLAB = [2.0, 1.0, 0.5], [0.01, 0.004, 0.001]  # slab.toml


def check_mixed(out, png, tol_single, tol_chain):
    print("well-mixed chain: relative error of the mean concentration of each member at the output times")
    print(f"  {'t [s]':>8} {'nuclide1 vs exp':>16} {'nuclide2':>10} {'nuclide3':>10}")
    worst1 = worst_chain = 0.0
    for t, path in series(out):
        if t <= 0:
            continue
        fr = Frame(path)
        ref = bateman(t, LAMBDA_MIXED)
        err = [abs(fr[f"C.{n}"][fr.fluid].mean() - r) / r for n, r in zip(NAMES, ref)]
        # the single decay: member 1 at up to three half-lives (t <= 3 ln 2 / lambda_1)
        if t <= 3 * np.log(2) / LAMBDA_MIXED[0] * (1 + 1e-9):
            worst1 = max(worst1, err[0])
        worst_chain = max(worst_chain, *err)
        print(f"  {t:8.4g} {err[0]:16.3e} {err[1]:10.3e} {err[2]:10.3e}")
    h = history(out)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ts = np.linspace(0, h["time"][-1], 400)
    for k, (n, r) in enumerate(zip(NAMES, bateman(ts, LAMBDA_MIXED))):
        ax.plot(h["time"][::4], h[f"species_{n}"][::4] / h["species_nuclide1"][0], "o", ms=2.5, color=f"C{k}",
                label=f"{n} (lambda = {LAMBDA_MIXED[k]:g} 1/s)")
        ax.plot(ts, r, "-", color=f"C{k}", lw=1)
    finish(fig, ax, png, "t [s]", "C / C0", "Decay chain 1 -> 2 -> 3: SPH totals (markers) vs Bateman (lines)")
    print(f"  largest error: nuclide1 vs C0 exp(-lambda t) up to 3 half-lives {worst1:.3e} (tolerance {tol_single:g}), "
          f"chain vs Bateman {worst_chain:.3e} (tolerance {tol_chain:g})")
    return worst1 <= tol_single and worst_chain <= tol_chain


def check_slab(out, png, tol):
    print("diffusing chain: relative L2 error of each member's C(z) against the Fourier-Bateman solution")
    frames = [(t, p) for t, p in series(out) if t > 0]
    probe = line_probe(out, "z")
    fig, axes = plt.subplots(1, len(frames), figsize=(4.2 * len(frames), 4), sharey=True)
    zs = np.linspace(0, 1, 801)
    worst = 0.0
    for ax, (t, path) in zip(axes, frames):
        fr = Frame(path)
        z = fr.points[fr.fluid, 1]
        refs = chain_on_slab(z, t, LAMBDA_SLAB, D_SLAB, 0.45, 0.55, 1.0)
        errs = [relative_l2(fr[f"C.{n}"][fr.fluid], r) for n, r in zip(NAMES, refs)]
        worst = max(worst, *errs)
        print(f"  t = {t:4.2g} s  " + "  ".join(f"{n} {e:.3e}" for n, e in zip(NAMES, errs)))
        p = probe[min(probe, key=lambda k: abs(k - t))]
        for k, (n, r) in enumerate(zip(NAMES, chain_on_slab(zs, t, LAMBDA_SLAB, D_SLAB, 0.45, 0.55, 1.0))):
            ax.plot(zs, r, "-", color=f"C{k}", lw=1)
            ax.plot(p["y"][::4], p[f"C.{n}"][::4], "o", ms=2.5, color=f"C{k}", label=n)
        ax.set_xlim(0.2, 0.8)
        ax.set_title(f"t = {t:g} s")
    finish_panels(fig, axes, png, "z [m]", "C [kg/m$^3$]", "Decay chain with diffusion: SPH (markers) vs exact (lines)")
    print(f"  largest error {worst:.3e} (tolerance {tol:g})")
    return worst <= tol


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mixed", default="out")
    ap.add_argument("--slab", default="out-slab")
    a = ap.parse_args()
    ok = check_mixed(a.mixed, "decay-chain.png", 1e-4, 1e-3)
    ok &= check_slab(a.slab, "decay-chain-slab.png", 0.02)
    print(f"plots: {os.path.abspath('decay-chain.png')}, {os.path.abspath('decay-chain-slab.png')}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
