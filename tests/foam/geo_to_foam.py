"""geoToFoam (ctest label foam): a 2D rock becomes a one-cell-thick OpenFOAM mesh with the patch types
set (walls -> wall, front/back -> empty, periodic pairs -> cyclic) and checkMesh passing; a 3D .geo is
meshed as it is; rocks that cannot give what is asked for are refused with a message that says why."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_test import check, require_tools, run, root, tools  # noqa: E402
from foamtools import foam  # noqa: E402

GEO = os.path.join(root, "tutorials", "foam-crosscheck", "disc_cell.geo")


def geo_to_foam(*args):
    return subprocess.run([os.path.join(tools, "geoToFoam"), *args], capture_output=True, text=True)


def types(case):
    return {name: dict(e) for name, e in foam.read_boundary(case)}


def main():
    require_tools("gmsh", "gmshToFoam", "createPatch", "checkMesh")
    def checks(tmp):
        case = os.path.join(tmp, "cell")
        r = geo_to_foam(GEO, case, "--periodic", "x,y", "--setnumber", "n", "12")
        check(r.returncode == 0 and "checkMesh OK" in r.stdout, f"disc cell, periodic x,y: {r.stdout.strip() or r.stderr}")
        b = types(case)
        check(b["walls"]["type"] == "wall" and b["front"]["type"] == "empty" and b["back"]["type"] == "empty",
              "walls are wall, front and back are empty")
        pairs = {"left": "right", "right": "left", "bottom": "top", "top": "bottom"}
        check(all(b[p]["type"] == "cyclic" and b[p]["neighbourPatch"] == q for p, q in pairs.items()),
              "left/right and bottom/top are cyclic pairs")
        check(all(b[p]["nFaces"] == b[q]["nFaces"] for p, q in pairs.items()), "cyclic partners have as many faces")
        pts = foam.read_points(case)
        dz = pts[:, 2].max() - pts[:, 2].min()
        check(pts[:, 2].min() == 0 and 0.3e-3 / 12 < dz < 3e-3 / 12, f"one layer of thickness {dz:.3g} m (about the cell size)")

        plain = os.path.join(tmp, "plain")
        r = geo_to_foam(GEO, plain, "--setnumber", "n", "12", "--thickness", "1e-5")
        b = types(plain)
        check(r.returncode == 0 and b["left"]["type"] == "patch", "without --periodic the pairs stay plain patches")
        check(abs(foam.read_points(plain)[:, 2].max() - 1e-5) < 1e-18, "--thickness sets the extrusion")

        loose = os.path.join(tmp, "loose.geo")
        with open(GEO) as f:  # no Periodic statements, and a finer mesh on the right: the sides do not match
            text = "".join(ln for ln in f if not ln.startswith("Periodic"))
        open(loose, "w").write(text + "MeshSize{PointsOf{Curve{right()};}} = l / (1.3 * n);\n")
        r = geo_to_foam(loose, os.path.join(tmp, "loose"), "--periodic", "x", "--setnumber", "n", "12")
        check(r.returncode != 0 and "not periodic in x" in r.stderr and "Periodic Curve" in r.stderr,
              "a .geo whose sides do not match is refused for --periodic x: " + (r.stderr.strip() or r.stdout).splitlines()[0])
        r = geo_to_foam(GEO, os.path.join(tmp, "z"), "--periodic", "z")
        check(r.returncode != 0 and "cannot be periodic in z" in r.stderr, "a 2D rock cannot be periodic in z")
        bare = os.path.join(tmp, "bare.geo")
        open(bare, "w").write('SetFactory("OpenCASCADE");\nRectangle(1) = {0, 0, 0, 1, 1};\n')
        r = geo_to_foam(bare, os.path.join(tmp, "bare"))
        check(r.returncode != 0 and "Physical" in r.stderr, "a .geo without Physical groups is refused: " + r.stderr.strip())

        box = os.path.join(tmp, "box.geo")
        open(box, "w").write("""SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {0.5, 0.5, 0.5, 0.3};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
MeshSize{:} = 0.25;
Physical Volume("fluid") = {3};
Physical Surface("grain") = {7};
Physical Surface("sides") = {1, 2, 3, 4, 5, 6};
""")
        r = geo_to_foam(box, os.path.join(tmp, "box"))
        b = types(os.path.join(tmp, "box")) if r.returncode == 0 else {}
        check(r.returncode == 0 and b.get("grain", {}).get("type") == "wall" and b.get("sides", {}).get("type") == "patch",
              f"3D rock: tetrahedra, grain -> wall ({r.stdout.strip() or r.stderr.strip()})")

    run("geoToFoam-test-", checks, "geoToFoam makes checked OpenFOAM meshes")


if __name__ == "__main__":
    main()
