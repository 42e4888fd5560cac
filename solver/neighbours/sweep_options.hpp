#pragma once
// How a backend sweeps its cells (neighbour_loop.hpp) and which sweep it runs: switches for benchmarks,
// the same pairs and the same sums either way.
#include <optional>

namespace porosph {

struct SweepOptions {
  bool by_rows = true;      // cell-relative storage: each x-row of adjacent cells as one index range
  bool cull = true;         // skip the adjacent cells that lie wholly beyond a particle's search radius
  bool fixed_terms = true;  // the sweep built for the case's terms where one is (sph/term_set.hpp)
  // cell-relative storage: particles ordered by x within their cell, so that a row walk stops where the
  // particle's reach along x ends (neighbour_loop.hpp). Unset: the backend's default, on for CUDA in 3D
  // only (CUDA in 2D: only in a build with POROSPH_GPU_X_ORDER_SWEEP).
  std::optional<bool> x_order = std::nullopt;
  // cell-relative storage: a row's candidates tested 32 at a time into a bit mask before their pairs are
  // summed (neighbour_loop.hpp; CUDA: only in a build with POROSPH_GPU_ROW_MASK_SWEEP)
  bool row_masks = false;
};

}  // namespace porosph
