#pragma once
// Visits the neighbours of a particle: the particles of the cells around its own (cell_grid.hpp) that
// lie within the kernel support. On the GPU (and cpu-float) positions are kept relative to their cell's
// corner, so the pair vector is
//   r_ij = rel_i - rel_j + shift,  shift = -(cell offset) * cell size,
// which also gives the nearest periodic image without any wrap logic in the physics; the CPU keeps them
// relative to the domain origin (double), and a shift is then only a periodic image.
#include <algorithm>

#include "core/lanes4.hpp"
#include "neighbours/cell_grid.hpp"

namespace porosph {

// Distance along one axis from a point at x (0 <= x < cs, from its own cell's corner) to the cell k cells
// away.
template <class Real>
PSPH_HD Real cell_gap(int k, Real x, Real cs) {
  return k > 0 ? static_cast<Real>(k) * cs - x : k < 0 ? x - static_cast<Real>(k + 1) * cs : Real(0);
}

// Storage relative to the cell corners: always on the GPU, which keeps the other branches out of its
// kernels.
template <int D, class Real>
PSPH_HD bool cell_relative_storage(const CellGrid<D, Real>& g) {
  return PSPH_DEVICE_CODE || g.cell_relative;
}

// What r_ij gains from a cell k cells away along d whose index the periodic wrap changed by `wrapped`
// (+n for a cell below the start, -n past the end, 0 inside): the whole-cell shift for cell-relative
// positions, only the periodic image for positions relative to the domain origin.
template <int D, class Real>
PSPH_HD Real cell_shift(const CellGrid<D, Real>& g, int d, int k, int wrapped) {
  if (cell_relative_storage(g)) return -static_cast<Real>(k) * g.cell_size_r[d];
  return wrapped > 0 ? static_cast<Real>(g.length[d]) : wrapped < 0 ? -static_cast<Real>(g.length[d]) : Real(0);
}

// The part of the adjacent cells a particle can reach: at is its offset from its own cell's corner, and a
// cell whose nearest point lies farther than sqrt(limit2) is skipped (limit2 < 0: nothing is skipped).
// In 3D this skips a third of the candidates with cells of half a support, a quarter with cells of one.
template <int D, class Real>
struct Reachable {
  Vec<Real, D> at;
  Real limit2;

  // The squared search radius with a margin far above the rounding of the pair distances, so that a
  // skipped cell never holds a particle that the distance test would have accepted.
  PSPH_HD static Real limit_for(Real radius2) { return radius2 * (Real(1) + Real(1) / Real(1024)); }
  PSPH_HD bool beyond(Real gap2) const { return limit2 >= Real(0) && gap2 > limit2; }
  // With a skin (CellGrid::skin) the particle and each candidate may lie up to skin / 2 outside the cells
  // they were sorted into: the gaps are then taken from the particle's offset clamped into its cell (off
  // by at most skin / 2) and compared with the radius widened by the skin, so no cell that can hold a
  // neighbour is skipped.
  PSPH_HD void widen_for_skin(const CellGrid<D, Real>& g) {
    if (!(g.skin > Real(0)) || limit2 < Real(0)) return;
    for (int d = 0; d < D; ++d) {
      const Real cs = g.cell_size_r[d];
      at[d] = at[d] < Real(0) ? Real(0) : at[d] > cs ? cs : at[d];
    }
    const Real r = sqrt_of(limit2) + g.skin;
    limit2 = r * r;
  }
};

// The steps of a row walk as functions, for the batched GPU sweep (batched_neighbour_loop.hpp), which sets
// up each range afresh. for_each_adjacent_row keeps the wrap, and for_each_x_run the runs, written out:
// calling wrap_cell or x_run there changes the code of the GPU sweeps that were timed.
//
// Wraps the cell coordinate c (own cell + offset) into 0..n-1 in a periodic direction; false when it lies
// outside a bounded one.
PSPH_HD bool wrap_cell(int& c, int n, bool periodic) {
  if (c < 0 || c >= n) {
    if (!periodic) return false;
    c += c < 0 ? n : -n;
  }
  return true;
}

// Narrows the x-offsets lo..hi of a row of adjacent cells to those the particle can reach, across2 being
// the squared y (and z) gap to the row. (Two plain loops: the same test as a lambda costs the 3D GPU
// sweep 12 more bytes of spills.)
template <int D, class Real>
PSPH_HD void trim_reachable_x(const CellGrid<D, Real>& g, const Reachable<D, Real>& reach, Real across2, int& lo,
                              int& hi) {
  for (Real gx = cell_gap(lo, reach.at[0], g.cell_size_r[0]); lo < 0 && reach.beyond(across2 + gx * gx);
       gx = cell_gap(lo, reach.at[0], g.cell_size_r[0]))
    ++lo;
  for (Real gx = cell_gap(hi, reach.at[0], g.cell_size_r[0]); hi > 0 && reach.beyond(across2 + gx * gx);
       gx = cell_gap(hi, reach.at[0], g.cell_size_r[0]))
    --hi;
}

// Calls row(row_key, cx, shift, lo, hi, across2) for each existing x-row of cells adjacent to the own cell
// (periodic wrap applied in y and z) that the particle can reach: row_key is the key of the row's cell
// x = 0, cx the own cell's x, shift holds the row's y (and z) shift, lo..hi (within -reach..reach) the
// x-offsets of the row's reachable cells and across2 the squared y (and z) gap to the row. Scalar cell coordinates (no
// small arrays indexed in loops) keep everything in registers on the GPU.
template <int D, class Real, class Row>
PSPH_HD void for_each_adjacent_row(const CellGrid<D, Real>& g, uint32_t own_key, const Reachable<D, Real>& reach,
                                   Row&& row) {
  const int nx = g.ncell[0], ny = g.ncell[1], nz = D == 3 ? g.ncell[D - 1] : 1;
  const int cx = static_cast<int>(own_key % static_cast<uint32_t>(nx));
  const int cy = static_cast<int>((own_key / static_cast<uint32_t>(nx)) % static_cast<uint32_t>(ny));
  const int cz = D == 3 ? static_cast<int>(own_key / (static_cast<uint32_t>(nx) * static_cast<uint32_t>(ny))) : 0;
  const bool py = g.periodic(1), pz = D == 3 && g.periodic(D - 1);
  const int R = g.reach;
  const int zlo = D == 3 ? -R : 0, zhi = D == 3 ? R : 0;
  for (int dz = zlo; dz <= zhi; ++dz) {
    int z = cz + dz;
    if (z < 0 || z >= nz) {
      if (!pz) continue;
      z += z < 0 ? nz : -nz;
    }
    const Real gz = D == 3 ? cell_gap(dz, reach.at[D - 1], g.cell_size_r[D - 1]) : Real(0);
    if (reach.beyond(gz * gz)) continue;
    for (int dy = -R; dy <= R; ++dy) {
      int y = cy + dy;
      if (y < 0 || y >= ny) {
        if (!py) continue;
        y += y < 0 ? ny : -ny;
      }
      const Real gy = cell_gap(dy, reach.at[1], g.cell_size_r[1]);
      const Real across2 = gz * gz + gy * gy;
      if (reach.beyond(across2)) continue;
      int lo = -R, hi = R;
      trim_reachable_x(g, reach, across2, lo, hi);
      Vec<Real, D> shift;
      shift[0] = Real(0);
      shift[1] = cell_shift(g, 1, dy, y - (cy + dy));
      if constexpr (D == 3) shift[D - 1] = cell_shift(g, D - 1, dz, z - (cz + dz));
      row(static_cast<uint32_t>(nx) * (static_cast<uint32_t>(y) + static_cast<uint32_t>(ny) * static_cast<uint32_t>(z)),
          cx, shift, lo, hi, across2);
    }
  }
}

// Calls visit(cell, shift) for the own cell and each existing adjacent cell it can reach (periodic wrap
// applied).
template <int D, class Real, class Visit>
PSPH_HD void for_each_adjacent_cell(const CellGrid<D, Real>& g, uint32_t own_key, const Reachable<D, Real>& reach,
                                    Visit&& visit) {
  const int nx = g.ncell[0];
  const bool px = g.periodic(0);
  for_each_adjacent_row(g, own_key, reach, [&](uint32_t row, int cx, Vec<Real, D> shift, int lo, int hi, Real) {
    for (int dx = lo; dx <= hi; ++dx) {
      int x = cx + dx;
      if (x < 0 || x >= nx) {
        if (!px) continue;
        x += x < 0 ? nx : -nx;
      }
      shift[0] = cell_shift(g, 0, dx, x - (cx + dx));
      visit(row + static_cast<uint32_t>(x), shift);
    }
  });
}

// The x-cells cx + lo .. cx + hi as runs of consecutive cells in increasing offset: wrapped from the far
// end, in range, wrapped from the start (the first and last only in a periodic x). run(xa, xb, dxa): cells
// xa..xb, dxa being the offset of xa from cx before wrapping.
template <int D, class Real, class Run>
PSPH_HD void for_each_x_run(const CellGrid<D, Real>& g, int cx, int lo, int hi, Run&& run) {
  const int nx = g.ncell[0];
  const bool px = g.periodic(0);
  if (px && cx + lo < 0) run(cx + lo + nx, nx - 1, lo);
  const int xa = cx + lo < 0 ? 0 : cx + lo;
  run(xa, cx + hi >= nx ? nx - 1 : cx + hi, xa - cx);
  if (px && cx + hi >= nx) run(0, cx + hi - nx, nx - cx);
}

// The x-cells cx + lo .. cx + hi as up to three runs of consecutive cells in increasing offset: run 0
// wrapped from the far end, 1 in range, 2 wrapped from the start (0 and 2 only in a periodic x). Run r
// is cells xa..xb, dxa being the offset of xa from cx before wrapping; false when it is empty.
template <int D, class Real>
PSPH_HD bool x_run(const CellGrid<D, Real>& g, int cx, int lo, int hi, int r, int& xa, int& xb, int& dxa) {
  const int nx = g.ncell[0];
  const bool px = g.periodic(0);
  if (r == 0) {
    xa = cx + lo + nx, xb = nx - 1, dxa = lo;
    return px && cx + lo < 0;
  }
  if (r == 2) {
    xa = 0, xb = cx + hi - nx, dxa = nx - cx;
    return px && cx + hi >= nx;
  }
  xa = cx + lo < 0 ? 0 : cx + lo;
  xb = cx + hi >= nx ? nx - 1 : cx + hi;
  dxa = xa - cx;
  return xa <= xb;
}

// Swept by rows: the adjacent cells of one x-row are consecutive keys, so their particles are one index
// range (cell_begin holds prefix sums, so empty cells do not break it). With cell-relative storage the
// loop steps the x-shift at each cell boundary; relative to the domain origin the shift of a run is only
// its periodic image (in 2D the host walks those with for_each_in_adjacent_rows_from_origin). The particles, their
// order and their shifts are those of for_each_adjacent_cell (same sums, bit for bit); what it saves is the per-cell
// loop set-up, which at a few particles per cell is much of a sweep's cost.
template <int D, class Real, class Visit>
PSPH_HD void for_each_in_adjacent_rows(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                       const Reachable<D, Real>& reach, int blocks, Visit&& visit) {
  const uint32_t T = g.total_cells;
  for_each_adjacent_row(g, own_key, reach, [&](uint32_t row, int cx, Vec<Real, D> shift, int lo, int hi, Real) {
    for_each_x_run(g, cx, lo, hi, [&](int xa, int xb, int dxa) {
      for (int block = 0; block < blocks; ++block) {
        const uint32_t k0 = row + static_cast<uint32_t>(xa) + static_cast<uint32_t>(block) * T;
        const uint32_t end = read_only(cell_begin + k0 + static_cast<uint32_t>(xb - xa) + 1);
        uint32_t j = read_only(cell_begin + k0);
        if (!cell_relative_storage(g)) {
          shift[0] = cell_shift(g, 0, dxa, xa - cx - dxa);
          for (; j < end; ++j) visit(j, shift);
          continue;
        }
        uint32_t bound = read_only(cell_begin + k0 + 1);
        int dx = dxa;
        shift[0] = cell_shift(g, 0, dx, 0);
        for (; j < end; ++j) {
          while (j >= bound) {  // into the next non-empty cell of the segment
            ++dx;
            shift[0] = cell_shift(g, 0, dx, 0);
            bound = read_only(cell_begin + k0 + static_cast<uint32_t>(dx - dxa) + 1);
          }
          visit(j, shift);
        }
      }
    });
  });
}

// Which particles of each adjacent cell a sweep visits (CellGrid::sort_key puts fluid keys before walls).
enum class Candidates { fluid_only = 1, fluid_and_walls = 2 };

// The `self` of the candidate loops below: the visiting particle's index, whose own candidate is skipped, or
// EveryParticle for a sweep whose visit adds exactly zero for j = i (FluidPass in a fixed set), which then
// drops the test from every candidate (one instruction each on the GPU) and sums one pair more.
struct EveryParticle {};
PSPH_HD constexpr bool is_other(uint32_t j, uint32_t self) { return j != self; }
PSPH_HD constexpr bool is_other(uint32_t, EveryParticle) { return true; }

#if !PSPH_DEVICE_CODE
// The host's 2D walk for positions relative to the domain origin where nothing is culled (the CPU double
// backend turns the cull off in 2D): the candidates of for_each_in_adjacent_rows in the same order, so the
// sums are the same bit for bit. That walk still worked out the gaps of a cull that was off, and reached each run
// through nested lambdas: on the 2D dam break about 600 instructions per particle and sweep went into setting up rows
// (callgrind), a third of what the pairs cost. This one works out the x runs once per particle, then reads one index
// range per row and key block: 6 % fewer instructions in all. (Without the cull, 3D sweeps were 8 % slower:
// periodic_box3d.)
template <class Real, class Visit>
void for_each_in_adjacent_rows_from_origin(const CellGrid<2, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                           int blocks, Visit&& visit) {
  const int nx = g.ncell[0], ny = g.ncell[1];
  int c[2];
  g.cell_of_key(own_key, c);
  const int R = g.reach;
  const uint32_t T = g.total_cells;
  // The x-cells c[0] - R .. c[0] + R as runs (for_each_x_run's order): wrapped from the far end, in range,
  // wrapped from the start, each with its periodic image. Written out rather than through x_run,
  // wrap_cell and cell_shift, as in for_each_adjacent_row: built from those, this walk took 3 % more
  // instructions on the 2D dam break (callgrind, both integrators).
  int xa[3], xb[3], runs = 0;
  Real sx[3];
  if (g.periodic(0) && c[0] - R < 0)
    xa[runs] = c[0] - R + nx, xb[runs] = nx - 1, sx[runs++] = static_cast<Real>(g.length[0]);
  xa[runs] = std::max(c[0] - R, 0), xb[runs] = std::min(c[0] + R, nx - 1), sx[runs++] = Real(0);
  if (g.periodic(0) && c[0] + R >= nx)
    xa[runs] = 0, xb[runs] = c[0] + R - nx, sx[runs++] = -static_cast<Real>(g.length[0]);
  Vec<Real, 2> shift;
  for (int dy = -R; dy <= R; ++dy) {
    int y = c[1] + dy;
    shift[1] = Real(0);
    if (y < 0 || y >= ny) {
      if (!g.periodic(1)) continue;
      shift[1] = y < 0 ? static_cast<Real>(g.length[1]) : -static_cast<Real>(g.length[1]);
      y += y < 0 ? ny : -ny;
    }
    const uint32_t row = static_cast<uint32_t>(nx) * static_cast<uint32_t>(y);
    for (int r = 0; r < runs; ++r) {
      shift[0] = sx[r];
      for (int block = 0; block < blocks; ++block) {
        const uint32_t k0 = row + static_cast<uint32_t>(xa[r]) + static_cast<uint32_t>(block) * T;
        const uint32_t end = cell_begin[k0 + static_cast<uint32_t>(xb[r] - xa[r]) + 1];
        for (uint32_t j = cell_begin[k0]; j < end; ++j) visit(j, shift);
      }
    }
  }
}
#endif

// Every candidate j (the particle itself included) with its shift, in the cells that a particle at rel
// (its ParticleView::xr) can reach within sqrt(radius2) (radius2 < 0: all adjacent cells): the fluid
// and, unless only fluid is asked for, the wall particles of each adjacent cell (two key ranges per
// cell, CellGrid::sort_key). cell_begin holds the first index of every sort key and, last, n: key k is
// [cell_begin[k], cell_begin[k + 1]).
template <int D, class Real, class Visit>
PSPH_HD void for_each_neighbour(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_sort_key,
                                const Vec<Real, D>& rel, Real radius2, Visit&& visit,
                                Candidates which = Candidates::fluid_and_walls) {
  const int blocks = static_cast<int>(which);
  const uint32_t own_key = g.cell_of_sort_key(own_sort_key);
#if !PSPH_DEVICE_CODE
  if constexpr (D == 2) {
    if (!cell_relative_storage(g) && (!g.cull || radius2 < Real(0))) {
      for_each_in_adjacent_rows_from_origin(g, cell_begin, own_key, blocks, visit);
      return;
    }
  }
#endif
  Reachable<D, Real> reach{rel, radius2 < Real(0) || !g.cull ? Real(-1) : Reachable<D, Real>::limit_for(radius2)};
  if (!cell_relative_storage(g)) {  // the offset from the own cell's corner
    int c[D];
    g.cell_of_key(own_key, c);
    for (int d = 0; d < D; ++d) reach.at[d] = rel[d] - static_cast<Real>(c[d]) * g.cell_size_r[d];
  }
  reach.widen_for_skin(g);
  if (g.row_sweep || !cell_relative_storage(g)) {
    for_each_in_adjacent_rows(g, cell_begin, own_key, reach, blocks, visit);
    return;
  }
  const uint32_t T = g.total_cells;
  for_each_adjacent_cell(g, own_key, reach, [&](uint32_t k, const Vec<Real, D>& shift) {
    for (int block = 0; block < blocks; ++block, k += T) {
      const uint32_t end = read_only(cell_begin + k + 1);
      for (uint32_t j = read_only(cell_begin + k); j < end; ++j) visit(j, shift);
    }
  });
}

// With the particles of each cell in x order (CellGrid::x_bits): the candidates of every x-row that the
// particle at rel can reach within sqrt(radius2), walked from its own column outwards, as visit(j, xj,
// at), xj being j's position slot and at the particle as seen from j's cell (rel + shift), so that
// r_ij = at - x_j: the shift is added once per cell, not once per candidate. Along a row the particles come in
// increasing x (to within x_slack), so each walk stops at the first one beyond the row's reach along x,
//   sqrt(radius2 - across2) + x_slack,
// where cells of a whole reach each hold particles up to a cell width short of it: in 3D a quarter
// fewer candidates than the row sweep with cells of half a support (bench/README.md). The forward walk
// covers the own cell and those after it, the backward walk the cells before it, each through the
// periodic wrap in x where there is one.
//
// ByCell: each cell's particles in a loop of their own, which has no test for the cell's end in it; the
// particles, their order and their shifts are the same. The host's walk (5 % fewer instructions on the
// cpu-float 3D dam break). Not the GPU's: there a rejected candidate takes 22 SASS instructions instead of
// 25, but the lanes that wait at cell ends, where a warp's particles reach different cells, made the 3D
// sweeps 13-15 % slower (H200, bench/RESULTS.md 2026-12-24).
inline constexpr bool kXWalkByCell = !PSPH_DEVICE_CODE;
template <bool ByCell = kXWalkByCell, int D, class Real, class Visit>
PSPH_HD void for_each_x_ordered_candidate(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                          const Lanes4<Real>* xr, const Vec<Real, D>& rel, Real radius2, int blocks,
                                          Visit&& visit) {
  const Real limit2 = Reachable<D, Real>::limit_for(radius2);
  const Reachable<D, Real> reach{rel, g.cull ? limit2 : Real(-1)};
  const uint32_t T = g.total_cells;
  const int nx = g.ncell[0];
  const bool px = g.periodic(0);
  for_each_adjacent_row(g, own_key, reach, [&](uint32_t row, int cx, Vec<Real, D> shift, int lo, int hi, Real across2) {
    Vec<Real, D> at;
    for (int d = 1; d < D; ++d) at[d] = rel[d] + shift[d];
    const Real along2 = limit2 - across2;
    const Real along = (along2 > Real(0) ? sqrt_of(along2) : Real(0)) + g.x_slack;
    for (int block = 0; block < blocks; ++block) {
      const uint32_t base = row + static_cast<uint32_t>(block) * T;
      // Particles j .. end - 1, j in cell key k (dx cells from cx), the keys after k consecutive; false
      // once one lies beyond reach.
      const auto forward = [&](uint32_t k, uint32_t j, uint32_t end, int dx) {
        if constexpr (!ByCell) {
          if (j >= end) return true;
          uint32_t bound = read_only(cell_begin + k + 1);
          at[0] = rel[0] + cell_shift(g, 0, dx, 0);
          for (; j < end; ++j) {
            while (j >= bound) {  // into the next non-empty cell
              ++dx, ++k;
              at[0] = rel[0] + cell_shift(g, 0, dx, 0);
              bound = read_only(cell_begin + k + 1);
            }
            const auto& xj = read_only(xr + j);
            if (at[0] - xj.c[0] < -along) return false;
            visit(j, xj, at);
          }
        } else {
          for (; j < end; ++dx, ++k) {
            const uint32_t bound = read_only(cell_begin + k + 1), stop = bound < end ? bound : end;
            at[0] = rel[0] + cell_shift(g, 0, dx, 0);
            for (; j < stop; ++j) {
              const auto& xj = read_only(xr + j);
              if (at[0] - xj.c[0] < -along) return false;
              visit(j, xj, at);
            }
          }
        }
        return true;
      };
      // Particles j - 1 down to begin, j - 1 in cell key k (dx cells from cx), the keys before k consecutive.
      const auto backward = [&](uint32_t k, uint32_t j, uint32_t begin, int dx) {
        if constexpr (!ByCell) {
          if (j <= begin) return true;
          uint32_t bound = read_only(cell_begin + k);
          at[0] = rel[0] + cell_shift(g, 0, dx, 0);
          while (j > begin) {
            --j;
            while (j < bound) {  // into the previous non-empty cell
              --dx, --k;
              at[0] = rel[0] + cell_shift(g, 0, dx, 0);
              bound = read_only(cell_begin + k);
            }
            const auto& xj = read_only(xr + j);
            if (at[0] - xj.c[0] > along) return false;
            visit(j, xj, at);
          }
        } else {
          for (; j > begin; --dx, --k) {
            const uint32_t bound = read_only(cell_begin + k), stop = bound > begin ? bound : begin;
            at[0] = rel[0] + cell_shift(g, 0, dx, 0);
            while (j > stop) {
              --j;
              const auto& xj = read_only(xr + j);
              if (at[0] - xj.c[0] > along) return false;
              visit(j, xj, at);
            }
          }
        }
        return true;
      };
      // The row's cells within the grid, split at the own column: an empty row costs three loads.
      const uint32_t xlo = static_cast<uint32_t>(cx + lo > 0 ? cx + lo : 0);
      const uint32_t xhi = static_cast<uint32_t>(cx + hi < nx ? cx + hi : nx - 1);
      const uint32_t first = read_only(cell_begin + base + xlo), last = read_only(cell_begin + base + xhi + 1);
      if (first == last && !px) continue;
      const uint32_t own = read_only(cell_begin + base + static_cast<uint32_t>(cx));
      // forward: cx .. cx + hi, past the end into cells 0.. in a periodic x
      if (forward(base + static_cast<uint32_t>(cx), own, last, 0) && px && cx + hi >= nx)
        forward(base, read_only(cell_begin + base),
                read_only(cell_begin + base + static_cast<uint32_t>(cx + hi - nx) + 1), nx - cx);
      // backward: cx - 1 .. cx + lo, past the start into cells ..nx - 1 in a periodic x
      if (backward(base + static_cast<uint32_t>(cx) - 1u, own, first, -1) && px && cx + lo < 0)
        backward(base + static_cast<uint32_t>(nx) - 1u, read_only(cell_begin + base + static_cast<uint32_t>(nx)),
                 read_only(cell_begin + base + static_cast<uint32_t>(cx + lo + nx)), -cx - 1);
    }
  });
}

// The x-ordered walk is in the GPU's 3D sweeps, where it is the CUDA backend's default: 7 % faster on
// the 3D dam break (2.77 M particles, H100, bench/RESULTS.md 2026-12-21), where a model of lockstep warps
// on a lattice (bench/warp_model.py) had predicted 1 %. In the 2D sweeps only in a build that asks for it
// (CMake option POROSPH_GPU_X_ORDER_SWEEP): there it was 2 % slower on the porous channel, and behind a
// runtime switch alone its code changes the register allocation of the plain sweep.
#if defined(POROSPH_GPU_X_ORDER_SWEEP) || !PSPH_DEVICE_CODE
template <int D>
inline constexpr bool kXOrderSweepCompiled = true;
#else
template <int D>
inline constexpr bool kXOrderSweepCompiled = D == 3;
#endif
// The same for the row masks (POROSPH_GPU_ROW_MASK_SWEEP), untimed on a GPU too.
#if defined(POROSPH_GPU_ROW_MASK_SWEEP) || !PSPH_DEVICE_CODE
inline constexpr bool kRowMaskSweepCompiled = true;
#else
inline constexpr bool kRowMaskSweepCompiled = false;
#endif

// The walk through the cells of one run of a row (consecutive keys from k0, the first dxa cells from the
// own cell's column): dx is the cell that holds the current index, bound the end of that cell.
struct RunCursor {
  const uint32_t* cell_end;  // cell_begin + k0 + 1, so that cell_end[dx - dxa] ends cell dx
  int dxa, dx;
  uint32_t bound;

  // Moves to the cell that holds j (not before the current one); true if it moved.
  PSPH_HD bool to(uint32_t j) {
    const bool moved = j >= bound;
    while (j >= bound) bound = read_only(cell_end + (++dx - dxa));
    return moved;
  }
};

// The pairs of for_each_neighbour_within in the same order (the same sums, bit for bit), tested 32
// candidates of a row at a time into a bit mask before any pair is summed (CellGrid::row_masks,
// cell-relative storage). A warp runs the sums of a chunk as often as its thread with the most accepted
// pairs needs, not once for each candidate that any thread accepts: in a model of lockstep warps on a
// lattice (bench/warp_model.py; 3D, cells of half a support) 284 sums per warp instead of 409, for 174
// accepted pairs per thread. The sums reload the neighbour's slot (an L1 hit) rather than keep 32 of them.
template <int D, class Real, class Self, class Visit>
PSPH_HD void for_each_neighbour_within_by_masks(const CellGrid<D, Real>& g, const uint32_t* cell_begin,
                                                uint32_t own_sort_key, const Lanes4<Real>* xr, const Vec<Real, D>& ri,
                                                Real support2, Self self, Visit&& visit, Candidates which) {
  using V = Vec<Real, D>;
  const int blocks = static_cast<int>(which);
  const Reachable<D, Real> reach{ri, g.cull ? Reachable<D, Real>::limit_for(support2) : Real(-1)};
  const uint32_t T = g.total_cells;
  const auto pair_vector = [&](uint32_t j, const V& shift, Lanes4<Real>& xj) {
    xj = read_only(xr + j);
    V rij;
    for (int d = 0; d < D; ++d) rij[d] = ri[d] - xj.c[d] + shift[d];
    return rij;
  };
  const auto run = [&](uint32_t row, V shift, int xa, int xb, int dxa) {
    for (int block = 0; block < blocks; ++block) {
      const uint32_t k0 = row + static_cast<uint32_t>(xa) + static_cast<uint32_t>(block) * T;
      const uint32_t end = read_only(cell_begin + k0 + static_cast<uint32_t>(xb - xa) + 1);
      RunCursor tests{cell_begin + k0 + 1, dxa, dxa, read_only(cell_begin + k0 + 1)}, sums = tests;
      for (uint32_t j0 = read_only(cell_begin + k0); j0 < end; j0 += 32u) {
        const uint32_t n = end - j0 < 32u ? end - j0 : 32u;
        uint32_t mask = 0;
        Lanes4<Real> xj;
        shift[0] = cell_shift(g, 0, tests.dx, 0);
        for (uint32_t b = 0; b < n; ++b) {
          if (tests.to(j0 + b)) shift[0] = cell_shift(g, 0, tests.dx, 0);
          if (norm2(pair_vector(j0 + b, shift, xj)) < support2 && is_other(j0 + b, self)) mask |= 1u << b;
        }
        shift[0] = cell_shift(g, 0, sums.dx, 0);
        for (; mask; mask &= mask - 1u) {
          const uint32_t j = j0 + static_cast<uint32_t>(lowest_bit(mask));
          if (sums.to(j)) shift[0] = cell_shift(g, 0, sums.dx, 0);
          const V rij = pair_vector(j, shift, xj);
          visit(j, rij, norm2(rij), xj.c[3]);
        }
      }
    }
  };
  const auto row = [&](uint32_t row_key, int cx, const V& shift, int lo, int hi, Real) {
    for_each_x_run(g, cx, lo, hi, [&](int xa, int xb, int dxa) { run(row_key, shift, xa, xb, dxa); });
  };
  for_each_adjacent_row(g, g.cell_of_sort_key(own_sort_key), reach, row);
}

// Every j with |r_ij|^2 < support2 that is_other(j, self), as visit(j, r_ij, r2, rho_j): the neighbour's position
// slot (ParticleView::xr) carries its density, which every sweep needs, in the same load. (Compacting the
// candidates into a branch-free batch first was tried on the CPU and was 10 % slower on the 2D dam break.)
template <int D, class Real, class Self, class Visit>
PSPH_HD void for_each_neighbour_within(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                       const Lanes4<Real>* xr, const Vec<Real, D>& ri, Real support2, Self self,
                                       Visit&& visit, Candidates which = Candidates::fluid_and_walls) {
  using V = Vec<Real, D>;
  if constexpr (kRowMaskSweepCompiled) {
    if (g.row_masks && support2 >= Real(0) && cell_relative_storage(g) && g.row_sweep) {
      for_each_neighbour_within_by_masks(g, cell_begin, own_key, xr, ri, support2, self, visit, which);
      return;
    }
  }
  if constexpr (kXOrderSweepCompiled<D>) {
    if (g.x_bits > 0 && support2 >= Real(0) && cell_relative_storage(g) && g.row_sweep) {
      // The tests of distance and self combined without a short circuit: on the GPU one branch per
      // candidate instead of two. (The CPU's loop below lost 9 % on the 2D dam break with it.)
      for_each_x_ordered_candidate(g, cell_begin, g.cell_of_sort_key(own_key), xr, ri, support2,
                                   static_cast<int>(which), [&](uint32_t j, const Lanes4<Real>& xj, const V& at) {
                                     V rij;
                                     for (int d = 0; d < D; ++d) rij[d] = at[d] - xj.c[d];
                                     const Real r2 = norm2(rij);
                                     if ((r2 < support2) & is_other(j, self)) visit(j, rij, r2, xj.c[3]);
                                   });
      return;
    }
  }
  const auto candidate = [&](uint32_t j, const Lanes4<Real>& xj, const V& shift) {
    if (!is_other(j, self)) return;
    V rij;
    for (int d = 0; d < D; ++d) rij[d] = ri[d] - xj.c[d] + shift[d];
    const Real r2 = norm2(rij);
    if (r2 < support2) visit(j, rij, r2, xj.c[3]);
  };
  for_each_neighbour(
      g, cell_begin, own_key, ri, support2, [&](uint32_t j, const V& shift) { candidate(j, read_only(xr + j), shift); },
      which);
}

}  // namespace porosph
