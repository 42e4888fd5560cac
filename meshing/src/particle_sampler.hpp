#pragma once
// MeshedModel -> particles on the lattice x = origin + (i + 1/2) dp:
//  - fluid: lattice points inside the fluid region;
//  - wall: lattice points outside the fluid whose closest boundary is a wall and that lie within
//    `layers` dp of a fluid particle (so every fluid particle has full kernel support), each with the
//    distance to the wall surface and the unit normal towards it (pointing into the fluid).
// Near curved walls the mesh is a polygon inside the true surface; points close to it are classified,
// and wall distances and normals measured, on the exact geometry when a SurfaceProjector can tell.
#include <string>
#include <vector>

#include "lattice.hpp"
#include "meshed_model.hpp"
#include "surface_projector.hpp"

namespace porosph::meshing {

struct SampleOptions {
  double dp = 0;
  double h_over_dp = 2.0;
  int layers = 0;  // 0: ceil(2h/dp)
};

struct WallGroup {
  std::string name;
  std::vector<double> position;  // 3 per particle
  std::vector<double> normal;    // 3 per particle, unit, into the fluid
  std::vector<double> distance;  // to the wall surface
  size_t size() const { return distance.size(); }
};

struct ParticleSample {
  Lattice lattice;  // its box is the case's [domain]
  double h = 0;
  int layers = 0;
  std::vector<double> fluid;              // 3 per particle
  std::vector<WallGroup> walls;           // one per wall group with particles, sorted by name
  std::vector<std::string> empty_groups;  // wall groups that got no particle
  double porosity_sampled = 0;            // fluid particles x dp^dim / model box
  double porosity_geometry = 0;           // fluid area or volume / model box
  double cad_band = 0;                    // points this close to the boundary mesh were classified on the CAD
  size_t cad_reclassified = 0;            // lattice points whose fluid/solid side the CAD corrected
  size_t mesh_normals = 0;                // wall particles measured on the mesh (the CAD could not tell)
  std::vector<uint8_t> inside;            // per lattice point: 1 fluid (for the geometry checks)

  size_t fluid_count() const { return fluid.size() / 3; }
  size_t wall_count() const;
};

// The lattice for a model: the model's box, grown by `layers` dp on non-periodic axes so that walls on
// the box sides get their particles. Periodic lengths must be whole numbers of dp (MeshError).
Lattice make_lattice(const MeshedModel& m, double dp, int layers, const std::string& file);

ParticleSample sample_particles(const MeshedModel& m, SurfaceProjector* cad, const SampleOptions& o,
                                const std::string& file);

}  // namespace porosph::meshing
