"""The two-rock column: SPH superficial velocity under the body force G, against porousSimpleFoam
(darcyColumn) with the permeabilities that the SPH unit cells gave, at that velocity. The SPH column is
periodic and body-force driven, so the pressure drop it stands for is G L (kinematic) over its length L."""
import argparse
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
tools = os.path.join(here, "..", "..", "foamTools")
sys.path.insert(0, os.path.join(tools, "python"))
from foamtools import sph_run  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sph-case", required=True)
    ap.add_argument("--sph-set", action="append", default=[])
    ap.add_argument("--cells", nargs=2, required=True, metavar=("JSON_C02", "JSON_C05"),
                    help="poreCrossCheck results of the cells, in flow order")
    ap.add_argument("--work", required=True)
    ap.add_argument("--json", required=True)
    a = ap.parse_args()

    case = sph_run.SphCase(a.sph_case, a.sph_set)
    hist = sph_run.history(os.path.join(a.sph_case, "out"), case.measure())
    t, ud, _ = hist[-1]
    drift = abs(ud[0] - hist[-2][1][0]) / abs(ud[0])
    ks = [json.load(open(p))["sph"]["k"] for p in a.cells]
    ell = json.load(open(a.cells[0]))["cell_side"]
    zones = [f"{i * ell!r}:{(i + 1) * ell!r}:{k!r}" for i, k in enumerate(ks)]
    out = os.path.join(a.work, "darcyColumn.json")
    cmd = [os.path.join(tools, "darcyColumn"), "--U", repr(float(ud[0])), "--nu", repr(case.nu), "--work", a.work + "/case",
           "--json", out, "--cells", "200"]
    for z in zones:
        cmd += ["--zone", z]
    os.makedirs(a.work, exist_ok=True)
    subprocess.run(cmd, check=True)
    dc = json.load(open(out))
    L = float(case.extent()[0])
    dp_sph = float(case.gravity[0]) * L
    res = {"cells_sph": "c = 0.2 then c = 0.5", "time": t, "drift": drift, "U_D": float(ud[0]), "G": float(case.gravity[0]),
           "L": L, "k_sph": ks, "dp_sph": dp_sph, "dp_foam": dc["dp_foam"], "dp_darcy": dc["dp_darcy"],
           "difference": dc["dp_foam"] / dp_sph - 1}
    with open(a.json, "w") as f:
        json.dump(res, f, indent=1)
    print(f"column: SPH U_D = {ud[0]:.6e} m/s at t = {t:g} s (changed {drift:.1e} over the last output interval); "
          f"porousSimpleFoam pressure drop {dc['dp_foam']:.6e} vs G L = {dp_sph:.6e} ({100 * res['difference']:+.2f} %)")


if __name__ == "__main__":
    main()
