"""system/ dictionaries shared by the drivers: ASCII output at full precision everywhere, so that
sphToFoam and the checks read OpenFOAM's files exactly."""

import os

from . import foam

SCHEMES_GENERIC = """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""


def control_dict(application, end, write_interval, delta=1, extra=""):
    return f"""
application     {application};
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {end};
deltaT          {delta};
writeControl    timeStep;
writeInterval   {write_interval};
purgeWrite      0;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
{extra}
"""


def write_mesh_case_system(case):
    """Enough system/ for the mesh utilities and for reading fields (kept where they exist)."""
    files = {
        "controlDict": control_dict("simpleFoam", 1, 1),
        "fvSchemes": SCHEMES_GENERIC,
        "fvSolution": "",
    }
    for name, body in files.items():
        path = os.path.join(case, "system", name)
        if not os.path.exists(path):
            foam.write_dict(path, body)
