#pragma once
// The end of a step for one particle: its integration (integrator.hpp), its new cell key (cell_keys.hpp)
// and its part of the step's statistics (reductions.hpp). Each depends on that particle alone, so the
// three run as one pass over the particles, a reduction whose functor also writes (both backends call
// it once per particle), instead of three passes that each read the state again.
#include "sph/cell_keys.hpp"
#include "sph/reductions.hpp"

namespace porosph {

template <int D, class Real, class Integrate>
struct StepEndFunctor {
  Integrate integrate;
  CellKeyFunctor<D, Real> bin;
  StepStatsFunctor<D, Real> stats;

  // With a skin the particle keeps the key and cell corner of its last sort (CellGrid::skin), and the
  // statistics carry how far it has drifted out of that cell.
  PSPH_HD StepStats operator()(uint32_t i) const {
    integrate(i);
    const bool keep_cell = bin.p.grid.skin > 0;
    if (keep_cell)
      bin.keep_cell(i);
    else
      bin(i);
    StepStats s = stats(i);
    if (keep_cell) s.drift = bin.drift(i);
    return s;
  }
};

}  // namespace porosph
