#pragma once
// Uniform cell grid over the domain box. Cells are at least support / reach wide, so a particle's
// neighbours lie within `reach` cells of its own: (2 reach + 1)^D cells. In a periodic direction the
// cell count divides the period exactly, which makes the periodic image of a neighbour a whole-cell shift.
#include "core/vec.hpp"
#include "neighbours/sweep_options.hpp"

namespace porosph {

template <int D, class Real>
struct CellGrid {
  double origin[D];     // domain minimum corner
  double length[D];     // domain extent
  double cell_size[D];  // >= support radius
  double inv_cell_size[D];
  Real cell_size_r[D];  // the same in working precision, for pair shifts
  int ncell[D];
  uint32_t periodic_mask;  // bit d set: direction d is periodic
  int reach;               // cells to search on each side (1: cells of one support, 2: half a support)
  // true: rel = position - corner of its cell (precise in float: the GPU); false: rel = position - domain
  // origin (double on the CPU), which lets a row of adjacent cells be swept as one index range.
  bool cell_relative;
  // With cell-relative storage: sweep each x-row of adjacent cells as one index range (true) or cell by
  // cell (false); the same pairs in the same order either way (neighbours/neighbour_loop.hpp).
  bool row_sweep = true;
  // Skip the adjacent cells that lie wholly beyond a particle's search radius (neighbour_loop.hpp); the
  // same pairs either way.
  bool cull = true;
  // With cell-relative storage, > 0: the particles of a cell are sorted by x to 1/2^x_bits of the cell
  // (the sort key's low bits, Stepper::sort_and_permute), so that along an x-row of cells they come in
  // increasing x to within x_slack and a walk along the row can stop once it is past the particle's reach.
  int x_bits = 0;
  // With cell-relative storage, swept by rows: test 32 candidates of a row into a bit mask before summing
  // any (neighbour_loop.hpp); the same pairs in the same order.
  bool row_masks = false;
  // > 0: cells are (support + skin) / reach wide, and the particles are re-sorted only once one of them
  // lies more than skin / 2 outside the cell it was sorted into (Stepper::finish_step); until then each
  // keeps the key and the cell corner of its last sort, so a pair within the support is still within
  // reach, and the cull widens its radius by the skin (Reachable::widen_for_skin, neighbour_loop.hpp).
  Real skin = Real(0);
  Real x_order_scale;    // 2^x_bits / cell_size_r[0]
  Real x_slack;          // cell_size_r[0] / 2^x_bits
  uint32_t total_cells;  // cells in the grid

  PSPH_HD bool periodic(int d) const { return (periodic_mask >> d) & 1u; }

  // Sort keys: a fluid particle's key is its cell index, a wall's is its cell index + total_cells, so
  // that after sorting all fluid particles precede all walls (GPU warps then hold one kind and the fluid
  // sweeps skip the wall block whole), and the lost sentinel 2 total_cells comes last.
  PSPH_HD uint32_t lost_key() const { return 2u * total_cells; }
  PSPH_HD uint32_t key_count() const { return 2u * total_cells + 1u; }
  PSPH_HD uint32_t sort_key(uint32_t cell, bool wall) const { return wall ? cell + total_cells : cell; }
  PSPH_HD uint32_t cell_of_sort_key(uint32_t key) const { return key >= total_cells ? key - total_cells : key; }
  // The sort key with x_bits of the position along x in its cell below it (x_bits > 0).
  PSPH_HD uint32_t x_ordered_key(uint32_t key, Real rel_x) const {
    const Real t = rel_x * x_order_scale;
    const uint32_t q_max = (1u << x_bits) - 1u;
    const uint32_t q = t > Real(0) ? (t < static_cast<Real>(q_max) ? static_cast<uint32_t>(t) : q_max) : 0u;  // NaN: 0
    return key << x_bits | q;
  }

  PSPH_HD uint32_t key_of(const int c[D]) const {
    uint32_t k = static_cast<uint32_t>(c[D - 1]);
    for (int d = D - 2; d >= 0; --d) k = k * static_cast<uint32_t>(ncell[d]) + static_cast<uint32_t>(c[d]);
    return k;
  }
  PSPH_HD void cell_of_key(uint32_t k, int c[D]) const {
    for (int d = 0; d < D; ++d) {
      c[d] = static_cast<int>(k % static_cast<uint32_t>(ncell[d]));
      k /= static_cast<uint32_t>(ncell[d]);
    }
  }

  // Wraps a coordinate into [origin, origin + length) in a periodic direction.
  PSPH_HD double wrap(double x, int d) const {
    if (!periodic(d)) return x;
    const double rel = x - origin[d];
    if (rel >= 0.0 && rel < length[d]) return x;
    double w = rel - length[d] * floor(rel / length[d]);
    if (w >= length[d]) w -= length[d];  // floor rounding at the upper edge
    return origin[d] + w;
  }

  // Cell coordinates of a (wrapped) position; false when it is outside the grid.
  PSPH_HD bool cell_of(const double p[D], int c[D]) const {
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      const double s = (p[d] - origin[d]) * inv_cell_size[d];
      int ci = static_cast<int>(floor(s));
      if (ci < 0 || ci >= ncell[d] || !(s == s)) {
        inside = false;
        ci = 0;
      }
      c[d] = ci;
    }
    return inside;
  }

  PSPH_HD double cell_origin(int c, int d) const { return origin[d] + c * cell_size[d]; }
  PSPH_HD double rel_origin(int c, int d) const { return cell_relative ? cell_origin(c, d) : origin[d]; }
};

}  // namespace porosph
