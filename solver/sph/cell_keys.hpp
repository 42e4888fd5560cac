#pragma once
// Per particle: wrap into the periodic box, find the cell, store the cell key and the position relative
// to the cell corner or the domain origin (see CellGrid::cell_relative), which the pair loop works with.
#include "sph/particle_view.hpp"

namespace porosph {

template <int D, class Real>
struct CellKeyFunctor {
  ParticleView<D, Real> p;

  PSPH_HD void operator()(uint32_t i) const {
    double x[D];
    for (int d = 0; d < D; ++d) {
      x[d] = p.grid.wrap(p.pos[d][i], d);
      p.pos[d][i] = x[d];
    }
    int c[D];
    if (!p.grid.cell_of(x, c)) {
      p.key[i] = p.grid.total_cells;  // sorts last, seen by nobody, counted as lost
      for (int d = 0; d < D; ++d) p.rel[d][i] = Real(0);
      return;
    }
    p.key[i] = p.grid.key_of(c);
    for (int d = 0; d < D; ++d) p.rel[d][i] = static_cast<Real>(x[d] - p.grid.rel_origin(c[d], d));
  }
};

}  // namespace porosph
