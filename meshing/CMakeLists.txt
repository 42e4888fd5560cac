# meshing: see README.md
