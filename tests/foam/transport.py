"""SPH species transport against scalarTransportFoam in the c = 0.2 disc cell (ctest label foam).

The SPH case tutorials/foam-crosscheck/tracer-c0.2 at the test resolution dp = l/20 (the tutorial runs
l/40), 20 s at Pe = U_D l / D ~ 10: the flow spins up from rest in ~0.1 s and carries a slab of tracer,
C = 1 for 0 < x < l/4, while it diffuses (D = 1e-9 m^2/s). poreCrossCheck gives the simpleFoam velocity
on the periodic (cyclic) mesh of the same cell (30 cells a side); transportCheck --sph-tracer runs
scalarTransportFoam (backward, dt = 0.25 s) from the same slab with the same D and compares at the SPH
output times 5, 10, 15, 20 s:
 - SPH tracer mass sum (m/rho0) C conserved to round-off: relative change < 1e-12 over every output and
   history row (measured 2e-15);
 - the OpenFOAM slab (cut out of the cells exactly) holds the SPH slab's mass to 0.1 % (the mesh's
   polygonal disc against the lattice; measured -0.04 %);
 - ||C_SPH - T_OF|| / ||T_OF - mean|| (volume-weighted, on the mesh) below 0.08. Resolution study
   (foamTools/README.md; largest over t = 5..20 s, 30-cell mesh): 0.064 at dp = l/20, 0.051 at l/32,
   0.034 at l/40 (0.017 up to 15 s, before the SPH flow rate drifts); the 40-cell mesh and backward's
   dt = 0.125 s change them by < 0.001, so the difference is the SPH side's. 0.08 is the l/20 figure
   plus 25 %, for compiler and platform round-off: the figure is not sensitive to it (one and two
   threads, and G changed by 2e-6 or 2e-5 relative, all give 0.0640); a D off by 2x gives 1.07 (D/2:
   0.37), no diffusion at all 0.75;
 - variance decay var(t)/var(0), SPH particles against OpenFOAM: within 10 % (measured +4..+7 % at
   l/20, +2 % at l/40; 2x D moves OpenFOAM's 20 s figure from 0.118 to 0.026).
Usage: transport.py POROSPH SPHTOFOAM
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_test import check, require_tools, root, run, tools  # noqa: E402

TEST_DP = "5e-5"  # l / 20
END = "20"
TOLERANCE = 0.08
VARIANCE_TOLERANCE = 0.10
MASS_TOLERANCE = 1e-12


def main():
    require_tools("gmsh", "gmshToFoam", "simpleFoam", "scalarTransportFoam", "setAlphaField")
    porosph, sph_to_foam = (os.path.abspath(p) for p in sys.argv[1:3])
    tut = os.path.join(root, "tutorials", "foam-crosscheck")
    case = os.path.join(tut, "tracer-c0.2")
    sets = [f"particles.dp={TEST_DP}", f"time.end={END}"]
    env = dict(os.environ, SPHTOFOAM=sph_to_foam)

    def checks(tmp):
        out = os.path.join(tmp, "sph")
        # One thread: 400 particles gain nothing from two, and ctest may run tests side by side.
        subprocess.run([porosph, "run", case, "--quiet", "--threads", "1", "--output", out]
                       + [a for s in sets for a in ("--set", s)], check=True)
        cc = os.path.join(tmp, "crosscheck")
        # Its permeability verdict is foam_permeability's business: here it provides the mesh and velocity.
        subprocess.run([os.path.join(tools, "poreCrossCheck"), "--geo", os.path.join(tut, "disc_cell.geo"),
                        "--setnumber", "c", "0.2", "--setnumber", "n", "30", "--sph-case", case, "--sph-out", out,
                        "--work", os.path.join(tmp, "foam"), "--report", cc]
                       + [a for s in sets for a in ("--sph-set", s)], env=env, capture_output=True, text=True)
        check(json.load(open(cc + ".json"))["foam"]["converged"], "simpleFoam converged on the 30-cell mesh")
        tr = os.path.join(tmp, "transport")
        r = subprocess.run([os.path.join(tools, "transportCheck"), "--crosscheck", cc + ".json", "--dt", "0.25",
                            "--ddt", "backward", "--slab", "0:2.5e-4", "--sph-tracer", out, "--sph-tolerance", str(TOLERANCE),
                            "--mass-tolerance", str(MASS_TOLERANCE), "--work", tr, "--report", tr],
                           env=env, capture_output=True, text=True)
        print(r.stdout, r.stderr)
        st = json.load(open(tr + ".json"))["sph_tracer"]
        check(st["times"] == [0.0, 5.0, 10.0, 15.0, 20.0], f"compared at the SPH output times {st['times']}")
        drift = max(st["mass_drift"], st["mass_drift_history"])
        check(drift < MASS_TOLERANCE, f"SPH tracer mass conserved: relative change {drift:.1e} (limit {MASS_TOLERANCE:g})")
        check(abs(st["initial_mass_difference"]) < 1e-3,
              f"same initial slab: OpenFOAM mass {100 * st['initial_mass_difference']:+.3f} % from the SPH one (limit 0.1 %)")
        check(st["l2_max"] < TOLERANCE, "SPH concentration vs scalarTransportFoam: L2 difference / spread "
              + ", ".join(f"{v:.4f}" for v in st["l2"][1:]) + f" at t = 5..20 s (limit {TOLERANCE:g})")
        decay = [(s / st["variance"][0]) / (f / st["variance_foam"][0]) for s, f in zip(st["variance"], st["variance_foam"])]
        check(max(abs(v - 1) for v in decay) < VARIANCE_TOLERANCE, "variance decay var(t)/var(0), SPH / OpenFOAM: "
              + ", ".join(f"{v:.3f}" for v in decay[1:]) + f" (limit {100 * VARIANCE_TOLERANCE:g} %)")
        check(r.returncode == 0 and os.path.getsize(tr + ".png") > 10000, "transportCheck passes and writes its plot")

    run("transport-test-", checks, "SPH transport agrees with scalarTransportFoam")


if __name__ == "__main__":
    main()
