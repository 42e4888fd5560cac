#pragma once
// Visits the candidate neighbours of a particle: every particle of the 3^D cells around its own.
// Positions are kept relative to their cell's corner, so the pair vector is
//   r_ij = rel_i - rel_j + shift,  shift = -(cell offset) * cell size,
// which also gives the nearest periodic image without any wrap logic in the physics.
#include "neighbours/cell_grid.hpp"

namespace porosph {

template <int D, class Real, class Visit>
PSPH_HD void for_each_neighbour(const CellGrid<D, Real>& g, const uint32_t* cell_start,
                                const uint32_t* cell_end, uint32_t own_key, Visit&& visit) {
  int c[D];
  g.cell_of_key(own_key, c);
  int n[D];
  Vec<Real, D> shift;
  const int zlo = D == 3 ? -1 : 0, zhi = D == 3 ? 1 : 0;
  for (int dz = zlo; dz <= zhi; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int off[3] = {dx, dy, dz};
        bool valid = true;
        for (int d = 0; d < D; ++d) {
          int v = c[d] + off[d];
          if (v < 0 || v >= g.ncell[d]) {
            if (!g.periodic(d)) {
              valid = false;
              break;
            }
            v = v < 0 ? v + g.ncell[d] : v - g.ncell[d];
          }
          n[d] = v;
          shift[d] = -static_cast<Real>(off[d]) * g.cell_size_r[d];
        }
        if (!valid) continue;
        const uint32_t k = g.key_of(n);
        const uint32_t end = cell_end[k];
        for (uint32_t j = cell_start[k]; j < end; ++j) visit(j, shift);
      }
    }
  }
}

}  // namespace porosph
