#pragma once
// The band of lattice points within a given distance of the fluid's boundary, each with its closest
// boundary facet. Periodic boundaries are no surface (the lattice wraps across them) and are skipped;
// across a periodic axis the closest facet may lie on the far side, so distances use periodic images.
#include <cstdint>
#include <vector>

#include "lattice.hpp"
#include "meshed_model.hpp"

namespace porosph::meshing {

struct BandPoint {
  int64_t index = 0;           // lattice point
  double x[3] = {0, 0, 0};     // its position in the frame of its facet (a periodic image if need be)
  double foot[3] = {0, 0, 0};  // closest point on the facet
  double d2 = 0;               // squared distance to it
  int32_t facet = -1;
};

struct BoundaryBand {
  std::vector<int32_t> slot;  // per lattice point: index into points, or -1 outside the band
  std::vector<BandPoint> points;
  const BandPoint* at(int64_t k) const { return slot[k] < 0 ? nullptr : &points[slot[k]]; }
};

// Every lattice point within `radius` of a wall or open facet. Each facet visits the points of its
// bounding box grown by radius, so the cost is about (facet size + 2 radius)^dim / dp^dim per facet.
BoundaryBand scan_boundary_band(const MeshedModel& m, const Lattice& lat, double radius);

}  // namespace porosph::meshing
