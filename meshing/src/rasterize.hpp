#pragma once
// Marks the lattice points that lie inside the fluid region's cells.
#include <cstdint>
#include <vector>

#include "lattice.hpp"
#include "meshed_model.hpp"

namespace porosph::meshing {

// inside[k] = 1 for every lattice point k inside some fluid simplex (points on a face count as inside).
// Cost: one barycentric test per lattice point of each simplex's bounding box.
std::vector<uint8_t> rasterize_fluid(const MeshedModel& m, const Lattice& lat);

}  // namespace porosph::meshing
