#pragma once
// Visits the neighbours of a particle: the particles of the cells around its own (cell_grid.hpp) that
// lie within the kernel support. Positions are kept relative to their cell's corner, so the pair vector is
//   r_ij = rel_i - rel_j + shift,  shift = -(cell offset) * cell size,
// which also gives the nearest periodic image without any wrap logic in the physics.
#include "core/lanes4.hpp"
#include "neighbours/cell_grid.hpp"

namespace porosph {

// Calls row(row_key, cx, shift) for each existing x-row of cells adjacent to the own cell (periodic wrap
// applied in y and z): row_key is the key of the row's cell x = 0, cx the own cell's x, and shift holds
// the row's y (and z) shift. Scalar cell coordinates (no small arrays indexed in loops) keep everything in
// registers on the GPU.
template <int D, class Real, class Row>
PSPH_HD void for_each_adjacent_row(const CellGrid<D, Real>& g, uint32_t own_key, Row&& row) {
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
    for (int dy = -R; dy <= R; ++dy) {
      int y = cy + dy;
      if (y < 0 || y >= ny) {
        if (!py) continue;
        y += y < 0 ? ny : -ny;
      }
      Vec<Real, D> shift;
      shift[0] = Real(0);
      shift[1] = -static_cast<Real>(dy) * g.cell_size_r[1];
      if constexpr (D == 3) shift[D - 1] = -static_cast<Real>(dz) * g.cell_size_r[D - 1];
      row(static_cast<uint32_t>(nx) * (static_cast<uint32_t>(y) + static_cast<uint32_t>(ny) * static_cast<uint32_t>(z)),
          cx, shift);
    }
  }
}

// Calls visit(cell, shift) for the own cell and each existing adjacent cell (periodic wrap applied).
template <int D, class Real, class Visit>
PSPH_HD void for_each_adjacent_cell(const CellGrid<D, Real>& g, uint32_t own_key, Visit&& visit) {
  const int nx = g.ncell[0], R = g.reach;
  const bool px = g.periodic(0);
  for_each_adjacent_row(g, own_key, [&](uint32_t row, int cx, Vec<Real, D> shift) {
    for (int dx = -R; dx <= R; ++dx) {
      int x = cx + dx;
      if (x < 0 || x >= nx) {
        if (!px) continue;
        x += x < 0 ? nx : -nx;
      }
      shift[0] = -static_cast<Real>(dx) * g.cell_size_r[0];
      visit(row + static_cast<uint32_t>(x), shift);
    }
  });
}

// The x-cells within reach of cell cx, as runs of consecutive cells in increasing offset: wrapped from
// the far end, in range, wrapped from the start (the first and last only in a periodic x). run(xa, xb,
// dxa): cells xa..xb, dxa being the offset of xa from cx before wrapping.
template <int D, class Real, class Run>
PSPH_HD void for_each_x_run(const CellGrid<D, Real>& g, int cx, Run&& run) {
  const int nx = g.ncell[0], R = g.reach;
  const bool px = g.periodic(0);
  if (px && cx - R < 0) run(cx - R + nx, nx - 1, -R);
  const int xa = cx - R < 0 ? 0 : cx - R;
  run(xa, cx + R >= nx ? nx - 1 : cx + R, xa - cx);
  if (px && cx + R >= nx) run(0, cx + R - nx, nx - cx);
}

// Cell-relative storage, swept by rows: the adjacent cells of one x-row are consecutive keys, so their
// particles are one index range, walked in one loop that steps the x-shift at each cell boundary. The
// particles, their order and their shifts are those of for_each_adjacent_cell (same sums, bit for bit);
// what it saves is the per-cell loop set-up, which at a few particles per cell is much of a sweep's cost.
template <int D, class Real, class Visit>
PSPH_HD void for_each_in_adjacent_rows(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                       int blocks, Visit&& visit) {
  const uint32_t T = g.total_cells;
  for_each_adjacent_row(g, own_key, [&](uint32_t row, int cx, Vec<Real, D> shift) {
    for_each_x_run(g, cx, [&](int xa, int xb, int dxa) {
      for (int block = 0; block < blocks; ++block) {
        const uint32_t k0 = row + static_cast<uint32_t>(xa) + static_cast<uint32_t>(block) * T;
        const uint32_t end = read_only(cell_begin + k0 + static_cast<uint32_t>(xb - xa) + 1);
        uint32_t j = read_only(cell_begin + k0), bound = read_only(cell_begin + k0 + 1);
        int dx = dxa;
        shift[0] = -static_cast<Real>(dx) * g.cell_size_r[0];
        for (; j < end; ++j) {
          while (j >= bound) {  // into the next non-empty cell of the segment
            ++dx;
            shift[0] = -static_cast<Real>(dx) * g.cell_size_r[0];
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

// Every candidate j (the particle itself included) with its shift: the fluid and, unless only fluid is
// asked for, the wall particles of each adjacent cell (two key ranges per cell, CellGrid::sort_key).
// cell_begin holds the first index of every sort key and, last, n: key k is [cell_begin[k], cell_begin[k + 1]).
template <int D, class Real, class Visit>
PSPH_HD void for_each_neighbour(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_sort_key,
                                Visit&& visit, Candidates which = Candidates::fluid_and_walls) {
  const int blocks = static_cast<int>(which);
  const uint32_t own_key = g.cell_of_sort_key(own_sort_key);
  const uint32_t T = g.total_cells;
  // GPU code is built for cell-relative storage only (the CUDA backend always uses it), which keeps the
  // row sweep's small arrays out of its kernels.
#if !PSPH_DEVICE_CODE
  if (g.cell_relative)
#endif
  {
    if (g.row_sweep)
      for_each_in_adjacent_rows(g, cell_begin, own_key, blocks, visit);
    else
      for_each_adjacent_cell(g, own_key, [&](uint32_t k, const Vec<Real, D>& shift) {
        for (int block = 0; block < blocks; ++block, k += T) {
          const uint32_t end = read_only(cell_begin + k + 1);
          for (uint32_t j = read_only(cell_begin + k); j < end; ++j) visit(j, shift);
        }
      });
    return;
  }
#if !PSPH_DEVICE_CODE
  // Positions relative to the domain origin: a shift is only a periodic image, and the cells of one
  // x-row are consecutive keys whose particles form one index range (cell_begin holds a counting
  // sort's prefix sums, so empty cells do not break the range).
  int c[D];
  g.cell_of_key(own_key, c);
  const int R = g.reach;
  Vec<Real, D> shift;
  int n[D];
  const int zlo = D == 3 ? -R : 0, zhi = D == 3 ? R : 0;
  for (int dz = zlo; dz <= zhi; ++dz) {
    for (int dy = -R; dy <= R; ++dy) {
      const int off[3] = {0, dy, dz};
      bool valid = true;
      for (int d = 1; d < D; ++d) {
        int v = c[d] + off[d];
        shift[d] = Real(0);
        if (v < 0 || v >= g.ncell[d]) {
          if (!g.periodic(d)) {
            valid = false;
            break;
          }
          shift[d] = v < 0 ? static_cast<Real>(g.length[d]) : -static_cast<Real>(g.length[d]);
          v = v < 0 ? v + g.ncell[d] : v - g.ncell[d];
        }
        n[d] = v;
      }
      if (!valid) continue;
      // the x-range, split where it wraps: a wrapped run sees the periodic image one length away
      for_each_x_run(g, c[0], [&](int xa, int xb, int dxa) {
        const int wrap = xa - c[0] - dxa;  // +nx, 0 or -nx
        shift[0] = wrap > 0 ? static_cast<Real>(g.length[0]) : wrap < 0 ? -static_cast<Real>(g.length[0]) : Real(0);
        n[0] = xa;
        const uint32_t k0 = g.key_of(n);
        n[0] = xb;
        const uint32_t k1 = g.key_of(n);
        for (int block = 0; block < blocks; ++block) {
          const uint32_t j1 = cell_begin[k1 + 1 + static_cast<uint32_t>(block) * T];
          for (uint32_t j = cell_begin[k0 + static_cast<uint32_t>(block) * T]; j < j1; ++j) visit(j, shift);
        }
      });
    }
  }
#endif
}

// Every j != self with |r_ij|^2 < support2, as visit(j, r_ij, r2, rho_j): the neighbour's position
// slot (ParticleView::xr) carries its density, which every sweep needs, in the same load. (Compacting the
// candidates into a branch-free batch first was tried on the CPU and was 10 % slower on the 2D dam break.)
template <int D, class Real, class Visit>
PSPH_HD void for_each_neighbour_within(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_key,
                                       const Lanes4<Real>* xr, const Vec<Real, D>& ri, Real support2, uint32_t self,
                                       Visit&& visit, Candidates which = Candidates::fluid_and_walls) {
  using V = Vec<Real, D>;
  for_each_neighbour(
      g, cell_begin, own_key,
      [&](uint32_t j, const V& shift) {
        if (j == self) return;
        const Lanes4<Real> xj = read_only(xr + j);
        V rij;
        for (int d = 0; d < D; ++d) rij[d] = ri[d] - xj.c[d] + shift[d];
        const Real r2 = norm2(rij);
        if (r2 < support2) visit(j, rij, r2, xj.c[3]);
      },
      which);
}

}  // namespace porosph
