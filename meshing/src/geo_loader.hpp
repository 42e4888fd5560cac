#pragma once
// .geo -> MeshedModel: gmsh opens and meshes the file; the fluid region (Physical Surface or Volume
// "fluid") and its boundary (groups, periodicity, normals into the fluid) are copied out.
#include <filesystem>
#include <string>
#include <vector>

#include "gmsh_session.hpp"
#include "meshed_model.hpp"

namespace porosph::meshing {

struct LoadOptions {
  std::filesystem::path geo;
  double dp = 0;
  double mesh_size = 0;                      // 0: dp in 2D, 2 dp in 3D (finer where the file asks)
  bool periodic[3] = {false, false, false};  // force these axes periodic (besides gmsh's Periodic)
};

// Boundary groups named like this (case-insensitive prefix) are open: no wall particles beyond them.
bool is_open_group(const std::string& name);

// Throws MeshError (file unreadable, gmsh error while reading or meshing, no "fluid" group, fluid not
// in one plane in 2D). Warnings about the input are appended to `warnings`.
MeshedModel load_geo(const LoadOptions& o, GmshSession& session, std::vector<std::string>& warnings);

}  // namespace porosph::meshing
