#pragma once
// Pack -> .geo text for gmsh's OpenCASCADE factory: the box minus the grains (periodic images included)
// is Physical "fluid"; the grain surfaces are Physical "grains"; the box sides are "left"/"right"
// (x), "bottom"/"top" (y), "front"/"back" (z); periodic axes get gmsh Periodic constraints so that
// the mesh (and an OpenFOAM cyclic patch made from it) matches across them.
#include <string>

#include "generators/grain_pack.hpp"

namespace porosph::meshing::gen {

struct GeoOptions {
  std::string command;   // the command line that made it, for the header
  double mesh_size = 0;  // > 0: written as the default of DefineConstant[lc] and Mesh.MeshSizeMax
};

std::string geo_text(const Pack& p, const GeoOptions& o);

// The names of the box sides, indexed [axis][0 low, 1 high].
extern const char* const kSideNames[3][2];

}  // namespace porosph::meshing::gen
