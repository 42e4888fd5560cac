"""Side by side: SPH, simpleFoam and Sangani & Acrivos for the disc arrays, the two-rock column against
porousSimpleFoam, and the transport run; prints the errors against the references, writes summary.png
and summary.txt, and exits non-zero when a tolerance is exceeded."""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cell", nargs=2, action="append", required=True, metavar=("C", "JSON"), help="poreCrossCheck result")
    ap.add_argument("--column", help="column.json written by Allrun")
    ap.add_argument("--transport", help="transportCheck result")
    ap.add_argument("--tracer", help="transportCheck --sph-tracer result (SPH concentration against T)")
    ap.add_argument("--png", default="summary.png")
    ap.add_argument("--txt", default="summary.txt")
    ap.add_argument("--column-tolerance", type=float, default=0.05)
    a = ap.parse_args()

    cells = [(float(c), load(p)) for c, p in a.cell]
    lines = ["permeability of a square array of discs, k/l^2 (Sangani & Acrivos 1982 exact)",
             f"{'c':>5} {'exact':>10} {'simpleFoam':>11} {'error':>8} {'SPH':>10} {'error':>8} {'SPH-OF':>8} {'L2(U)':>7}"]
    ok = True
    for c, r in cells:
        ex = r["exact_k_over_l2"]
        fe, se = r["foam"]["error"], r["sph"]["error"]
        ok = ok and abs(fe) <= 0.01 and abs(se) <= 0.05 and r["foam"]["converged"] and r["sph"]["drift"] <= 0.005
        lines.append(f"{c:5.2f} {ex:10.6f} {r['foam']['k_over_l2']:11.6f} {100 * fe:+7.2f}% {r['sph']['k_over_l2']:10.6f} "
                     f"{100 * se:+7.2f}% {100 * r['k_difference']:+7.2f}% {r['velocity_l2']:7.4f}")
    lines.append("tolerances: simpleFoam 1 %, SPH 5 % (L2(U): relative L2 difference of the velocity fields on the mesh)")
    col = load(a.column) if a.column else None
    if col:
        lines.append(f"two-rock column ({col['cells_sph']}): SPH U_D = {col['U_D']:.6e} m/s under G = {col['G']:g} m/s^2 over "
                     f"L = {col['L']:g} m, i.e. a kinematic pressure drop G L = {col['dp_sph']:.6e} m^2/s^2")
        lines.append(f"  porousSimpleFoam with d = 1/k_SPH of each cell at that U_D: {col['dp_foam']:.6e} m^2/s^2 "
                     f"({100 * col['difference']:+.2f} %, tolerance {100 * a.column_tolerance:g} %); Darcy in series "
                     f"{col['dp_darcy']:.6e}")
        ok = ok and abs(col["difference"]) <= a.column_tolerance
    tr = load(a.transport) if a.transport else None
    if tr:
        lines.append(f"transport ({tr['title']}): tracer fields with the SPH and simpleFoam velocities differ by "
                     f"{max(tr['l2_difference']):.4f} of the tracer's spread (L2) at most; variance left "
                     f"{tr['variance']['SPH'][-1] / tr['variance']['SPH'][0]:.4f} vs "
                     f"{tr['variance']['simpleFoam'][-1] / tr['variance']['simpleFoam'][0]:.4f}")
    st = load(a.tracer)["sph_tracer"] if a.tracer else None
    if st:
        lines.append(f"SPH tracer (dp = {st['dp']:g} m) against scalarTransportFoam: L2 difference / spread "
                     f"{st['l2_max']:.4f} at most for t > 0 (tolerance {st['tolerance']}); SPH tracer mass to "
                     f"{max(st['mass_drift'], st['mass_drift_history']):.0e} (tolerance {st['mass_tolerance']:g}); "
                     f"variance left {st['variance'][-1] / st['variance'][0]:.4f} vs "
                     f"{st['variance_foam'][-1] / st['variance_foam'][0]:.4f}")
        ok = ok and st["pass"]
    lines.append("result: " + ("PASS" if ok else "FAIL"))
    text = "\n".join(lines)
    print(text)
    with open(a.txt, "w") as f:
        f.write(text + "\n")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    ax = axes[0]
    cs = np.array([c for c, _ in cells])
    w = 0.025
    ax.bar(cs - w, [r["exact_k_over_l2"] for _, r in cells], w, label="Sangani-Acrivos", color="k")
    ax.bar(cs, [r["foam"]["k_over_l2"] for _, r in cells], w, label="simpleFoam", color="C1")
    ax.bar(cs + w, [r["sph"]["k_over_l2"] for _, r in cells], w, label="SPH", color="C0")
    ax.set_yscale("log")
    ax.set_xlabel("solid fraction c")
    ax.set_ylabel("k / l^2")
    ax.set_xticks(cs)
    ax.legend()
    ax.set_title("permeability of a square array of discs")
    ax = axes[1]
    labels, values = [], []
    for c, r in cells:
        labels += [f"OF c={c:g}", f"SPH c={c:g}"]
        values += [100 * r["foam"]["error"], 100 * r["sph"]["error"]]
    if col:
        labels.append("column dp")
        values.append(100 * col["difference"])
    ax.bar(range(len(values)), values, color=["C1", "C0"] * len(cells) + ["C2"] * bool(col))
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(range(len(values)))
    ax.set_xticklabels(labels, rotation=20, fontsize=8)
    ax.set_ylabel("error [%]")
    ax.set_title("errors against the references")
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print(f"plot: {os.path.abspath(a.png)}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
