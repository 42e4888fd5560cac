#pragma once
// Writes a structured box of hexahedra as an ASCII OpenFOAM polyMesh, for tests that need a mesh
// without running OpenFOAM. Patches xmin, xmax, ymin, ymax, zmin, zmax, each with the type asked for.
#include <array>
#include <filesystem>
#include <functional>
#include <string>

namespace porosph::test {

struct BlockMeshSpec {
  std::array<int, 3> cells{4, 3, 1};
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 0.1};
  std::array<std::string, 6> patch_types{"patch", "patch", "wall", "wall", "empty", "empty"};
  // Optional map of every point (e.g. a shear) applied after the regular layout.
  std::function<std::array<double, 3>(std::array<double, 3>)> map;
};

// Writes CASE/constant/polyMesh/{points,faces,owner,neighbour,boundary}; returns the polyMesh directory.
std::filesystem::path write_block_poly_mesh(const std::filesystem::path& case_dir, const BlockMeshSpec& spec);

}  // namespace porosph::test
