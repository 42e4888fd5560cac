#pragma once
// The fluid region's mesh for OpenFOAM's gmshToFoam: ASCII msh 2.2 with only the fluid cells
// (Physical Volume "fluid") and its boundary faces, one Physical Surface per boundary group. A 2D model
// is extruded one cell thick along z (prisms/hexahedra) with both faces in "frontAndBack".
#include <filesystem>
#include <string>
#include <vector>

#include "meshed_model.hpp"

namespace porosph::meshing {

struct FoamMeshInfo {
  std::vector<std::string> patches;  // boundary group names, sorted (2D: with "frontAndBack")
  size_t cells = 0;
  double thickness = 0;  // 2D: extent along z, from z = 0
};

// The whole file as text (so the caller decides where and how to write it).
std::string foam_msh_text(const MeshedModel& m, double thickness, FoamMeshInfo& info);

}  // namespace porosph::meshing
