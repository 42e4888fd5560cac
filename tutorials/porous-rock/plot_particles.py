"""Plots meshed particles coloured by kind (fluid, and each wall group) into a PNG.

usage: plot_particles.py PARTICLES_DIR OUT.png [--normals]
PARTICLES_DIR holds porosph-mesh's particles.vtu and summary.json.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
import numpy as np


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    folder, png = sys.argv[1], sys.argv[2]
    normals = "--normals" in sys.argv[3:]
    summary = json.load(open(os.path.join(folder, "summary.json")))
    m = meshio.read(os.path.join(folder, "particles.vtu"))
    p = m.points
    kind = m.point_data["kind"].ravel()
    group = m.point_data["group"].ravel()
    dp = summary["dp"]
    fig, ax = plt.subplots(figsize=(9, 9 * np.ptp(p[:, 1]) / max(np.ptp(p[:, 0]), 1e-300) + 1))
    # Squares one dp wide, a little larger so that neighbours touch on screen.
    size = max(0.5, (72 * fig.get_size_inches()[0] * 0.8 * dp / np.ptp(p[:, 0])) ** 2 * 1.4)
    fluid = kind == 0
    ax.scatter(p[fluid, 0], p[fluid, 1], s=size, c="tab:blue", marker="s", lw=0,
               label=f"fluid ({fluid.sum()})")
    colours = ["tab:brown", "tab:gray", "tab:orange", "tab:green", "tab:purple", "tab:red", "k"]
    for g, w in enumerate(summary["walls"]):
        sel = (kind == 1) & (group == g)
        ax.scatter(p[sel, 0], p[sel, 1], s=size, c=colours[g % len(colours)], marker="s", lw=0,
                   label=f"wall '{w['name']}' ({sel.sum()})")
        if normals:
            n = m.point_data["normal"]
            ax.quiver(p[sel, 0], p[sel, 1], n[sel, 0], n[sel, 1], scale=1 / (0.8 * dp), scale_units="xy",
                      width=0.001)
    lo, hi = summary["model_box"]["min"], summary["model_box"]["max"]
    ax.plot([lo[0], hi[0], hi[0], lo[0], lo[0]], [lo[1], lo[1], hi[1], hi[1], lo[1]], "k--", lw=0.8,
            label="model box")
    por = summary["porosity"]
    ax.set_title(f"{os.path.basename(summary['geo'])}: dp = {dp:g}, porosity sampled {por['sampled']:.4f}"
                 f" (geometry {por['geometry']:.4f})")
    ax.set_aspect("equal")
    ax.grid(False)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=3, fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"plot: {png}")


if __name__ == "__main__":
    main()
