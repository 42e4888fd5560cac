"""Permeability of the c = 0.2 square array of discs (ctest label foam), against Sangani & Acrivos'
exact k/l^2 = 0.019406:
 - simpleFoam on the gmsh mesh of disc_cell.geo (30 cells a side, 3000 cells): within 1 % (measured
   +0.02 %);
 - SPH (porosph, the tutorial's case at the test resolution dp = l/40 instead of l/64): within 5 %
   (measured +2.9 %; the error at this resolution is mostly the lattice's porosity, 0.8025 for 0.8;
   at l/64, the tutorial's, -0.3 %);
 - the two velocity fields on the mesh (sphToFoam) differ by less than 5 % in relative L2;
 - transportCheck with both fields: the tracer is conserved (1e-9) and stays within [0, 1] (to 1e-4),
   and the two tracer fields differ by less than 20 % of the tracer's spread (measured 9 %).
Also the darcyColumn driver: porousSimpleFoam through two zones in series gives Darcy's pressure drop
to 0.1 %.
Usage: permeability.py POROSPH SPHTOFOAM
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_test import check, require_tools, run, root, tools  # noqa: E402

EXACT = 0.019406  # Sangani & Acrivos (1982), c = 0.2
TEST_DP = "2.5e-5"  # l / 40


def main():
    require_tools("gmsh", "gmshToFoam", "simpleFoam", "porousSimpleFoam", "scalarTransportFoam", "blockMesh", "topoSet")
    porosph, sph_to_foam = (os.path.abspath(p) for p in sys.argv[1:3])
    tut = os.path.join(root, "tutorials", "foam-crosscheck")
    env = dict(os.environ, SPHTOFOAM=sph_to_foam)

    def checks(tmp):
        out = os.path.join(tmp, "sph")
        subprocess.run([porosph, "run", os.path.join(tut, "cell-c0.2"), "--quiet", "--threads", "2", "--output", out,
                        "--set", f"particles.dp={TEST_DP}"], check=True)
        report = os.path.join(tmp, "crosscheck")
        r = subprocess.run([os.path.join(tools, "poreCrossCheck"), "--geo", os.path.join(tut, "disc_cell.geo"),
                            "--setnumber", "c", "0.2", "--setnumber", "n", "30", "--sph-case", os.path.join(tut, "cell-c0.2"),
                            "--sph-set", f"particles.dp={TEST_DP}", "--sph-out", out, "--work", os.path.join(tmp, "foam"),
                            "--report", report, "--exact", str(EXACT), "--title", "c = 0.2 (test)"],
                           env=env, capture_output=True, text=True)
        print(r.stdout, r.stderr)
        res = json.load(open(report + ".json"))
        fe, se = res["foam"]["error"], res["sph"]["error"]
        check(res["foam"]["converged"] and abs(fe) <= 0.01, f"simpleFoam k/l^2 = {res['foam']['k_over_l2']:.6f}: {100 * fe:+.2f} % (limit 1 %)")
        check(abs(se) <= 0.05, f"SPH k/l^2 = {res['sph']['k_over_l2']:.6f} at dp = l/40: {100 * se:+.2f} % (limit 5 %)")
        check(res["sph"]["drift"] <= 0.005, f"SPH steady: U_D changed {res['sph']['drift']:.1e} over the last output interval")
        check(res["velocity_l2"] <= 0.05, f"velocity fields on the mesh: relative L2 difference {res['velocity_l2']:.4f} (limit 0.05)")
        check(r.returncode == 0 and os.path.getsize(report + ".png") > 10000, "poreCrossCheck passes and writes its plot")

        tr = os.path.join(tmp, "transport")
        subprocess.run([os.path.join(tools, "transportCheck"), "--crosscheck", report + ".json", "--D", "1e-10",
                        "--end", "40", "--dt", "0.5", "--outputs", "4", "--slab", "0:2.5e-4", "--work", tr, "--report", tr],
                       check=True, capture_output=True)
        t = json.load(open(tr + ".json"))
        lo = min(v[0] for v in t["range"].values())
        hi = max(v[1] for v in t["range"].values())
        # limitedLinear with Euler steps may over- or undershoot by about 1e-5
        check(max(abs(d) for d in t["mean_drift"].values()) < 1e-9 and lo > -1e-4 and hi < 1 + 1e-4,
              f"transport: tracer conserved (drift {max(abs(d) for d in t['mean_drift'].values()):.1e}) and within [{lo:.2g}, {hi:.6g}]")
        check(max(t["l2_difference"]) < 0.2, f"transport: tracer fields differ by {max(t['l2_difference']):.4f} of the spread (limit 0.2)")

        dc = os.path.join(tmp, "column.json")
        subprocess.run([os.path.join(tools, "darcyColumn"), "--zone", "0:1e-3:2e-8", "--zone", "1e-3:3e-3:2e-9", "--U", "1e-6",
                        "--nu", "1e-6", "--work", os.path.join(tmp, "column"), "--json", dc], check=True, capture_output=True)
        c = json.load(open(dc))
        check(c["converged"] and abs(c["difference"]) < 1e-3,
              f"porousSimpleFoam, two zones in series: pressure drop {100 * c['difference']:+.3f} % from Darcy's (limit 0.1 %)")

    run("permeability-test-", checks, "permeability cross-check within tolerance")


if __name__ == "__main__":
    main()
