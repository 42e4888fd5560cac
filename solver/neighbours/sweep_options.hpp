#pragma once
// How a backend sweeps its cells (neighbour_loop.hpp) and which sweep it runs: switches for benchmarks,
// the same pairs and the same sums either way.

namespace porosph {

struct SweepOptions {
  bool by_rows = true;      // cell-relative storage: each x-row of adjacent cells as one index range
  bool cull = true;         // skip the adjacent cells that lie wholly beyond a particle's search radius
  bool fixed_terms = true;  // the sweep built for the case's terms where one is (sph/term_set.hpp)
  // cell-relative storage: particles ordered by x within their cell, so that a row walk stops where the
  // particle's reach along x ends (neighbour_loop.hpp)
  bool x_order = true;
};

}  // namespace porosph
