#pragma once
// An OpenFOAM polyMesh as stored in constant/polyMesh (ASCII): points, faces, owner, neighbour,
// boundary. Read and checked for consistency; every error names the offending file.
#include <filesystem>
#include <string>
#include <vector>

#include "foam_reader.hpp"

namespace porosph::foam {

struct Patch {
  std::string name;
  std::string type;  // wall, patch, empty, cyclic, symmetryPlane, ...
  size_t start = 0, size = 0;
};

struct PolyMesh {
  std::filesystem::path dir;  // the polyMesh directory read
  std::vector<Vec3> points;
  std::vector<size_t> face_offsets;  // faces in compressed form: face f's points are
  std::vector<size_t> face_points;   // face_points[face_offsets[f] .. face_offsets[f + 1])
  std::vector<size_t> owner, neighbour;
  std::vector<Patch> patches;
  size_t n_cells = 0;

  size_t n_faces() const { return owner.size(); }
  size_t n_internal_faces() const { return neighbour.size(); }
};

// Reads CASE/constant/polyMesh (or a polyMesh directory given directly).
PolyMesh read_poly_mesh(const std::filesystem::path& case_or_polymesh_dir);

}  // namespace porosph::foam
