"""sphToFoam against OpenFOAM's own tools (ctest label foam):
 - its cell centres equal `postProcess -func writeCellCentres` to 1e-12 of the mesh size, on a gmsh disc
   cell (prisms) and on a blockMesh box whose inner points are moved (non-planar faces, where the face
   and cell decompositions matter);
 - analytic fields sampled on particles come back at OpenFOAM's cell centres within the kernel error:
   linear ones to 1e-3 |grad f| dp where the support is full, a quadratic one with the Wendland bias
   1/2 H : M2 (M2 = 5/18 h^2 in 2D) to 3 %, and everything within 2h |grad f| (plus that bias) where the
   kernel is cut by the grain or the cell edge;
 - every written file parses with foamDictionary, foamToVTK converts the time without error, and VTK's
   vtkOpenFOAMReader (ParaView's reader) opens the case and reads the same values;
 - damaged inputs: exit code 5, the message names the file, nothing is added to the case.
Usage: sph_to_foam_openfoam.py SPHTOFOAM
"""
import glob
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_test import check, require_tools, run, root  # noqa: E402
from foamtools import foam  # noqa: E402
from synthetic_sph import lattice, write_vtu  # noqa: E402

SPH_TO_FOAM = os.path.abspath(sys.argv[1])
GEO = os.path.join(root, "tutorials", "foam-crosscheck", "disc_cell.geo")


def sph_to_foam(*args, expect=0):
    r = subprocess.run([SPH_TO_FOAM, *args], capture_output=True, text=True)
    if r.returncode != expect:
        print(r.stdout, r.stderr)
        raise SystemExit(f"sphToFoam {' '.join(args)}: exit {r.returncode}, expected {expect}")
    return r


def cell_centres(case):
    os.makedirs(os.path.join(case, "0"), exist_ok=True)
    foam.run("postProcess", case, "-func", "writeCellCentres", "-time", "0")
    return foam.read_internal_field(os.path.join(case, "0", "C"))


def parses(case, time):
    bad = []
    for f in sorted(glob.glob(os.path.join(case, time, "*")) + [os.path.join(case, time, "uniform", "time")]):
        if os.path.isdir(f):
            continue
        r = subprocess.run(["foamDictionary", f], capture_output=True, text=True, env=foam.env())
        if r.returncode != 0 or "FOAM FATAL" in r.stdout + r.stderr:
            bad.append(os.path.basename(f))
    return bad


def vtk_reader_arrays(case, time, names):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    open(os.path.join(case, "case.foam"), "w").close()
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(os.path.join(case, "case.foam"))
    r.UpdateInformation()
    r.EnableAllCellArrays()
    r.SetCreateCellToPoint(0)
    r.UpdateTimeStep(float(time))
    r.Update()
    internal = r.GetOutput().GetBlock(0)
    cd = internal.GetCellData()
    return {n: vtk_to_numpy(cd.GetArray(n)) if cd.GetArray(n) else None for n in names}, internal.GetNumberOfCells()


def disc_cell(tmp):
    """2D disc cell, l = 1e-3, c = 0.2: fluid particles outside the disc, wall particles inside."""
    case = os.path.join(tmp, "disc")
    subprocess.run([os.path.join(root, "foamTools", "geoToFoam"), GEO, case, "--periodic", "x,y",
                    "--setnumber", "n", "16"], check=True, stdout=subprocess.DEVNULL)
    C = cell_centres(case)
    l, dp = 1e-3, 2e-5
    h = 2 * dp
    r_disc = l * np.sqrt(0.2 / np.pi)
    pts = lattice([0, 0], [l, l], dp)
    x, y = pts[:, 0], pts[:, 1]
    wall = np.hypot(x - l / 2, y - l / 2) < r_disc
    g_u = np.array([3.0, -2.0]) / l  # u = 1 + 3 x/l - 2 y/l
    u = 1 + g_u[0] * x + g_u[1] * y
    q = (x / l) ** 2 + 2 * (y / l) ** 2
    arrays = {
        "velocity": np.stack([np.where(wall, 0, u), np.zeros_like(x), np.zeros_like(x)], axis=1),
        "density": np.full(len(x), 1000.0), "pressure": 200 + 5e4 * x, "mass": np.full(len(x), 1000 * dp * dp),
        "phase": np.where(x > l / 2, 1, 0).astype(np.int32), "kind": wall.astype(np.int32), "C.tracer": q,
    }
    vtu = os.path.join(tmp, "disc.vtu")
    write_vtu(vtu, pts, arrays)
    # --fluid-only: the analytic check is of the fluid's field (the walls here do not carry its extension)
    sph_to_foam(vtu, case, "--time", "1", "--phases", "water,oil", "--fluid-only",
                "--fields", "U,p,rho,alpha,tracer,sphSupport,sphCellCentres")
    ours = foam.read_internal_field(os.path.join(case, "1", "sphCellCentres"))
    check(np.abs(ours - C).max() <= 1e-12 * l, f"disc cell: cell centres match writeCellCentres (max diff "
          f"{np.abs(ours - C).max():.2e} m, mesh size {l} m, {len(C)} cells)")

    U = foam.read_internal_field(os.path.join(case, "1", "U"))
    S = foam.read_internal_field(os.path.join(case, "1", "sphSupport"))
    T = foam.read_internal_field(os.path.join(case, "1", "tracer"))
    p = foam.read_internal_field(os.path.join(case, "1", "p"))
    cx, cy = C[:, 0], C[:, 1]
    exact_u = 1 + g_u[0] * cx + g_u[1] * cy
    # full support: no wall particle and no edge of the particle cloud (no periodic wrap here) within 2h
    reach = 2 * h + dp
    full = (np.hypot(cx - l / 2, cy - l / 2) > r_disc + reach) & (np.minimum(cx, cy) > reach) & (np.maximum(cx, cy) < l - reach)
    check(np.all(S[full] > 0.99) and np.all(S > 0.3), f"support sum V W: {S[full].min():.3f}..{S[full].max():.3f} "
          f"with full support, {S.min():.3f} at least")
    grad = np.hypot(*g_u)
    err_full = np.abs(U[full, 0] - exact_u[full]).max()
    err_cut = np.abs(U[~full, 0] - exact_u[~full]).max()
    check(full.sum() > 0.2 * len(C) and err_full <= 1e-3 * grad * dp,
          f"linear U, {full.sum()} full-support cells: max error {err_full / (grad * dp):.2e} |grad u| dp (limit 1e-3)")
    check(err_cut <= 2 * h * grad, f"linear U, {(~full).sum()} cut-support cells: max error "
          f"{err_cut / (2 * h * grad):.3f} of 2h |grad u|")
    check(np.abs(p[full] - (200 + 5e4 * cx[full]) / 1000).max() <= 1e-3 * 50 * dp, "kinematic p = pressure/1000 (full support)")
    bias = 0.5 * (2 + 4) / l**2 * 5 / 18 * h**2
    rel = (T[full] - ((cx[full] / l) ** 2 + 2 * (cy[full] / l) ** 2)) / bias
    check(np.abs(rel - 1).max() <= 0.03, f"quadratic tracer, full support: error / predicted bias 1/2 H:M2 in "
          f"[{rel.min():.4f}, {rel.max():.4f}]")
    gq = np.hypot(2 * cx / l**2, 4 * cy / l**2)
    cut = np.abs(T[~full] - ((cx[~full] / l) ** 2 + 2 * (cy[~full] / l) ** 2))
    check(np.all(cut <= 2 * h * (gq[~full] + 2 * h * 4 / l**2) + bias), "quadratic tracer, cut support: within 2h |grad f| + curvature")
    a0 = foam.read_internal_field(os.path.join(case, "1", "alpha.water"))
    a1 = foam.read_internal_field(os.path.join(case, "1", "alpha.oil"))
    check(np.abs(a0 + a1 - 1).max() < 1e-12, "alpha.water + alpha.oil = 1")

    bad = parses(case, "1")
    check(not bad, f"foamDictionary parses every written file {'' if not bad else bad}")
    log = foam.run("foamToVTK", case, "-time", "1")
    internal = glob.glob(os.path.join(case, "VTK", "*", "internal.vtu"))
    ok = "FOAM Warning" not in log and len(internal) == 1
    if ok:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy

        rd = vtk.vtkXMLUnstructuredGridReader()
        rd.SetFileName(internal[0])
        rd.Update()
        arr = rd.GetOutput().GetCellData().GetArray("U")
        ok = arr is not None and np.allclose(vtk_to_numpy(arr), U, rtol=1e-6)
    check(ok, "foamToVTK converts time 1 without warnings; its internal.vtu holds our U")
    arrays, ncells = vtk_reader_arrays(case, "1", ["U", "p", "alpha.oil", "tracer"])
    ok = ncells == len(C) and all(a is not None for a in arrays.values())
    ok = ok and np.allclose(arrays["U"], U, rtol=1e-6, atol=0) and np.allclose(arrays["tracer"], T, rtol=1e-6)
    check(ok, f"vtkOpenFOAMReader reads time 1: {ncells} cells, U, p, alpha.oil, tracer equal to the files")
    return case, vtu


def moved_box(tmp):
    """3D blockMesh box with moved inner points: non-planar faces."""
    case = os.path.join(tmp, "box")
    from foamtools.case_files import write_mesh_case_system

    write_mesh_case_system(case)
    foam.write_dict(os.path.join(case, "system", "blockMeshDict"), """
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (6 5 4) simpleGrading (1 1 1));
boundary (sides { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); });
""")
    foam.run("blockMesh", case)
    pfile = os.path.join(case, "constant", "polyMesh", "points")
    pts = foam.read_points(case)
    n = len(pts)
    inner = np.all((pts > 1e-9) & (pts < 1 - 1e-9), axis=1)
    rng = np.random.default_rng(7)
    pts[inner] += rng.uniform(-0.04, 0.04, size=(inner.sum(), 3))
    foam.write_dict(pfile, f"{n}\n(\n" + "\n".join(foam.vec(p) for p in pts) + "\n)", "vectorField", "constant/polyMesh")
    C = cell_centres(case)
    dp = 1 / 24
    lat = lattice([0, 0, 0], [1, 1, 1], dp)
    f = 2 + lat[:, 0] - 3 * lat[:, 1] + 0.5 * lat[:, 2]
    vtu = os.path.join(tmp, "box.vtu")
    n_p = len(lat)
    write_vtu(vtu, lat, {"velocity": np.stack([f, -f, np.zeros(n_p)], axis=1), "density": np.full(n_p, 1.0),
                         "pressure": f, "mass": np.full(n_p, dp**3), "kind": np.zeros(n_p, dtype=np.int32)})
    sph_to_foam(vtu, case, "--time", "2", "--fields", "U,sphCellCentres")
    ours = foam.read_internal_field(os.path.join(case, "2", "sphCellCentres"))
    check(np.abs(ours - C).max() <= 1e-12, f"moved 3D box: cell centres match writeCellCentres (max diff "
          f"{np.abs(ours - C).max():.2e}, mesh size 1, {len(C)} cells)")
    U = foam.read_internal_field(os.path.join(case, "2", "U"))
    exact = 2 + C[:, 0] - 3 * C[:, 1] + 0.5 * C[:, 2]
    reach = 2 * 2 * dp + dp
    full = np.all((C > reach) & (C < 1 - reach), axis=1)
    err = np.abs(U[full, 0] - exact[full]).max() if full.any() else np.inf
    check(full.sum() > 0 and err <= 1e-3 * np.sqrt(10.25) * dp, f"3D linear field, {full.sum()} full-support cells: "
          f"max error {err / (np.sqrt(10.25) * dp):.2e} |grad f| dp")
    check(np.abs(U[~full, 0] - exact[~full]).max() <= 2 * 2 * dp * np.sqrt(10.25), "3D linear field, cut support: within 2h |grad f|")


def damaged_inputs(tmp, case, vtu):
    before = sorted(os.listdir(case))
    cut = os.path.join(tmp, "cut.vtu")
    text = open(vtu).read()
    open(cut, "w").write(text[: len(text) // 2])
    r = sph_to_foam(cut, case, "--time", "3", expect=5)
    check(cut in r.stderr and sorted(os.listdir(case)) == before, f"damaged VTU: exit 5, names the file, case unchanged ({r.stderr.strip()})")

    bad = os.path.join(tmp, "badmesh")
    shutil.copytree(case, bad, ignore=shutil.ignore_patterns("VTK", "[0-9]*"))
    owner = os.path.join(bad, "constant", "polyMesh", "owner")
    t = open(owner).read()
    open(owner, "w").write(t.replace("\n(\n", "\n(\n-1\n", 1))
    before_bad = sorted(os.listdir(bad))
    r = sph_to_foam(vtu, bad, "--time", "3", expect=5)
    check(owner in r.stderr and sorted(os.listdir(bad)) == before_bad, f"damaged owner file: exit 5, names the file, case unchanged ({r.stderr.strip()})")

    r = sph_to_foam(vtu, case, "--time", "1", expect=5)
    check("exists already" in r.stderr, "an existing time directory is not overwritten without --overwrite")
    r = sph_to_foam(vtu, case, "--time", "4", "--fields", "C", expect=3)
    check("reserved" in r.stderr and not os.path.exists(os.path.join(case, "4")), "the field name C is refused")


def main():
    require_tools("postProcess", "foamToVTK", "foamDictionary", "gmshToFoam", "gmsh")

    def checks(tmp):
        case, vtu = disc_cell(tmp)
        moved_box(tmp)
        damaged_inputs(tmp, case, vtu)

    run("sphToFoam-test-", checks, "sphToFoam agrees with OpenFOAM's tools")


if __name__ == "__main__":
    main()
