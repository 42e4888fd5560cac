#pragma once
// What the sampler needs from a meshed .geo, copied out of gmsh into plain arrays: the fluid region's
// elements, the boundary of the fluid with its groups and roles, and the model's bounding box.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace porosph::meshing {

// A first-order mesh element: gmsh type code (1 line, 2 triangle, 3 quadrangle, 4 tetrahedron,
// 5 hexahedron, 6 prism, 7 pyramid) and its corner nodes (indices into MeshedModel::nodes).
struct Element {
  int type = 0;
  int count = 0;
  std::array<int32_t, 8> nodes{};
};

// What a boundary of the fluid is for the particles.
enum class BoundaryRole {
  wall,      // wall particles on its far side
  open,      // inlet/outlet: no particles beyond it
  periodic,  // the lattice wraps across it
};

struct BoundaryEntity {
  int tag = 0;        // gmsh entity tag (dimension dim - 1)
  std::string group;  // Physical name, else the box side ("xmin", ...), else "walls"
  BoundaryRole role = BoundaryRole::wall;
  int periodic_axis = -1;  // for periodic entities
};

struct MeshedModel {
  int dim = 2;
  std::string kernel;              // "OpenCASCADE" or "Built-in", for messages
  std::vector<double> nodes;       // 3 per node
  std::vector<Element> fluid;      // cells of the fluid region (as gmsh made them)
  std::vector<int32_t> simplices;  // the same cells cut into triangles/tetrahedra, dim + 1 nodes each

  // Boundary of the fluid region cut into segments (2D) or triangles (3D), dim nodes each, with the
  // entity they lie on and their unit normal pointing into the fluid.
  std::vector<int32_t> facets;
  std::vector<int> facet_entity;  // index into entities
  std::vector<double> facet_normal;
  std::vector<Element> boundary;         // the boundary elements as gmsh made them (for the OpenFOAM mesh)
  std::vector<int> boundary_entity;      // index into entities, per boundary element
  std::vector<BoundaryEntity> entities;  // every boundary entity of the fluid

  double box_min[3] = {0, 0, 0}, box_max[3] = {0, 0, 0};  // the whole model's bounding box
  double fluid_measure = 0;                               // area (2D) or volume (3D) of the fluid region
  std::string fluid_measure_source;                       // "CAD" or "mesh"
  double mesh_size = 0;                                   // the mesh size used
  double plane_z = 0;                                     // 2D: the plane of the model (nodes here are moved to z = 0)

  size_t facet_count() const { return facet_entity.size(); }
  const double* node(int32_t i) const { return &nodes[3 * static_cast<size_t>(i)]; }
  // The coordinates of n nodes (ids) into v, and their bounding box.
  void corners(const int32_t* ids, int n, const double* v[], double lo[3], double hi[3]) const {
    for (int d = 0; d < 3; ++d) {
      lo[d] = 1e300;
      hi[d] = -1e300;
    }
    for (int k = 0; k < n; ++k) {
      v[k] = node(ids[k]);
      for (int d = 0; d < 3; ++d) {
        lo[d] = v[k][d] < lo[d] ? v[k][d] : lo[d];
        hi[d] = v[k][d] > hi[d] ? v[k][d] : hi[d];
      }
    }
  }
};

}  // namespace porosph::meshing
