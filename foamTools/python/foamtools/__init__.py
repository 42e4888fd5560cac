"""Python side of foamTools: gmsh meshes, OpenFOAM dictionaries and runs, SPH outputs (see ../../README.md)."""
