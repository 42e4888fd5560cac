# foamTools: see README.md
