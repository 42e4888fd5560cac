"""Pore-scale Stokes flow with simpleFoam on a mesh made by geoToFoam, driven by a uniform body force,
and the permeability that follows from it.

The body force is fvOptions' vectorSemiImplicitSource in `specific` mode: an explicit source G (m/s^2)
added to the kinematic momentum equation, the same G that the SPH run gets as `[physics] gravity`.
Fully periodic cells have no pressure boundary, so the pressure level is pinned by pRefCell/pRefValue.
SIMPLEC (consistent) with a laminar Newtonian fluid: at the Reynolds numbers of permeability runs
(Re << 1) the convection term is negligible but kept, so the solve is the steady Navier-Stokes one.
"""

import os

import numpy as np

from . import foam
from .case_files import control_dict

CONSTRAINT_TYPES = ("empty", "cyclic", "cyclicAMI", "symmetry", "symmetryPlane", "wedge")


def boundary_field(case, wall, other, constraint=None):
    """boundaryField text: wall patches get `wall`, constraint patches their own type, others `other`."""
    out = []
    for name, entries in foam.read_boundary(case):
        t = dict(entries)["type"]
        if t in CONSTRAINT_TYPES:
            body = constraint or f"type {t};"
        elif t == "wall":
            body = wall
        else:
            body = other
        out.append(f"    {name} {{ {body} }}")
    return "boundaryField\n{\n" + "\n".join(out) + "\n}"


def write_transport(case, nu):
    foam.write_dict(os.path.join(case, "constant", "transportProperties"), f"transportModel Newtonian;\nnu {nu!r};")
    foam.write_dict(os.path.join(case, "constant", "turbulenceProperties"), "simulationType laminar;")


def setup(case, nu, G, iterations=3000, tolerance=1e-8):
    """simpleFoam input for the body-force-driven cell: U = 0 and p = 0 to start, no-slip walls."""
    write_transport(case, nu)
    foam.write_dict(os.path.join(case, "0", "U"), "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
                    + boundary_field(case, "type noSlip;", "type zeroGradient;"), "volVectorField", "0")
    foam.write_dict(os.path.join(case, "0", "p"), "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
                    + boundary_field(case, "type zeroGradient;", "type zeroGradient;"), "volScalarField", "0")
    foam.write_dict(os.path.join(case, "system", "controlDict"), control_dict("simpleFoam", iterations, iterations))
    foam.write_dict(os.path.join(case, "system", "fvSchemes"), """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    foam.write_dict(os.path.join(case, "system", "fvSolution"), f"""
solvers
{{
    p {{ solver GAMG; smoother GaussSeidel; tolerance 1e-14; relTol 0.01; }}
    U {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-14; relTol 0.01; }}
}}
SIMPLE
{{
    consistent yes;
    nNonOrthogonalCorrectors 1;
    pRefCell 0;
    pRefValue 0;
    residualControl {{ p {tolerance!r}; U {tolerance!r}; }}
}}
relaxationFactors {{ equations {{ U 0.9; ".*" 0.9; }} fields {{ p 1; }} }}
""")
    foam.write_dict(os.path.join(case, "system", "fvOptions"), f"""
bodyForce
{{
    type            vectorSemiImplicitSource;
    active          yes;
    selectionMode   all;
    volumeMode      specific;
    injectionRateSuSp
    {{
        U           ({foam.vec(G)} 0);
    }}
}}
""")


def solve(case):
    """Runs simpleFoam; returns (latest time name, iterations, converged)."""
    text = foam.run("simpleFoam", case)
    converged = "SIMPLE solution converged" in text
    t = foam.latest_time(case)
    return t, int(float(t)), converged


def cell_volumes(case, time):
    foam.run("postProcess", case, "-func", "writeCellVolumes", "-time", time, log=os.path.join(case, "log.writeCellVolumes"))
    return foam.read_internal_field(os.path.join(case, time, "V"))


def bounding_box(case):
    """Min and max corner of the mesh points."""
    pts = foam.read_points(case)
    return pts.min(axis=0), pts.max(axis=0)


def superficial_velocity(case, time, U=None):
    """U_D = (1/V_total) sum_cells U V: the mean velocity over the whole cell, solid included (the
    mesh covers the pores only; V_total is its bounding box, the unit cell)."""
    if U is None:
        U = foam.read_internal_field(os.path.join(case, time, "U"))
    V = cell_volumes(case, time)
    lo, hi = bounding_box(case)
    total = float(np.prod(hi - lo))
    return (U * V[:, None]).sum(axis=0) / total, V.sum() / total
