#pragma once
// Per particle: wrap into the periodic box, find the cell, store the cell key and the position relative
// to the cell corner or the domain origin (see CellGrid::cell_relative), which the pair loop works with.
#include "core/particle_tag.hpp"
#include "sph/particle_view.hpp"

namespace porosph {

// Bins one position: wrap into the periodic box, sort key (CellGrid::sort_key; lost_key() when outside),
// and the offset from the cell corner or the domain origin (CellGrid::cell_relative).
template <int D, class Real>
PSPH_HD void bin_point(const CellGrid<D, Real>& g, double x[D], bool wall, uint32_t& key, Real rel[D]) {
  for (int d = 0; d < D; ++d) x[d] = g.wrap(x[d], d);
  int c[D];
  if (!g.cell_of(x, c)) {
    key = g.lost_key();  // sorts last, seen by nobody, counted as lost
    for (int d = 0; d < D; ++d) rel[d] = Real(0);
    return;
  }
  key = g.sort_key(g.key_of(c), wall);
  for (int d = 0; d < D; ++d) rel[d] = static_cast<Real>(x[d] - g.rel_origin(c[d], d));
}

template <int D, class Real>
struct CellKeyFunctor {
  ParticleView<D, Real> p;

  PSPH_HD void operator()(uint32_t i) const {
    if (p.grid.cell_relative)
      rebin(i);
    else
      bin_absolute(i);
  }

  // Cell-relative storage (GPU): the key and rel are the position. A particle that left its cell moves
  // to the cell it is in now; rel is re-expressed from that cell's corner (exact: it only loses whole
  // cells), and a periodic index wraps.
  PSPH_HD void rebin(uint32_t i) const {
    const uint32_t k = p.key[i];
    if (k == p.grid.lost_key()) return;  // lost particles stay lost
    const bool wall = k >= p.grid.total_cells;
    int c[D];
    p.grid.cell_of_key(p.grid.cell_of_sort_key(k), c);
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      Real r = p.xr[i].c[d];
      const Real cs = p.grid.cell_size_r[d];
      if (!(r >= Real(0) && r < cs)) {
        if (!(r == r) || !(r - r == Real(0))) {  // NaN or Inf: nothing to bin
          inside = false;
          break;
        }
        int shift = static_cast<int>(floor(static_cast<double>(r) * p.grid.inv_cell_size[d]));
        r -= static_cast<Real>(shift) * cs;
        if (r < Real(0)) r += cs, --shift;  // rounding at the cell edges
        if (r >= cs) r -= cs, ++shift;
        c[d] += shift;
        if (p.grid.periodic(d)) {
          c[d] %= p.grid.ncell[d];
          if (c[d] < 0) c[d] += p.grid.ncell[d];
        } else if (c[d] < 0 || c[d] >= p.grid.ncell[d]) {
          inside = false;
        }
        p.xr[i].c[d] = r;
      }
    }
    p.key[i] = inside ? p.grid.sort_key(p.grid.key_of(c), wall) : p.grid.lost_key();
  }

  // With a skin, between sorts: the key stays that of the last sort, and absolute storage derives rel from
  // the moved position, unwrapped, so that the particle stays the image its cell holds.
  PSPH_HD void keep_cell(uint32_t i) const {
    if (p.grid.cell_relative) return;
    for (int d = 0; d < D; ++d) p.xr[i].c[d] = static_cast<Real>(p.pos[d][i] - p.grid.origin[d]);
  }

  // How far the particle lies outside the cell of its key (Euclidean), which a skin lets grow between
  // sorts (CellGrid::skin); infinite where the position is not finite, so that it forces a re-sort.
  PSPH_HD float drift(uint32_t i) const {
    const uint32_t k = p.key[i];
    if (k == p.grid.lost_key()) return 0.0f;
    int c[D] = {};
    if (!p.grid.cell_relative) p.grid.cell_of_key(p.grid.cell_of_sort_key(k), c);
    double out2 = 0;
    for (int d = 0; d < D; ++d) {
      const double r =
          p.grid.cell_relative ? static_cast<double>(p.xr[i].c[d]) : p.pos[d][i] - p.grid.cell_origin(c[d], d);
      const double cs = p.grid.cell_size[d];
      const double o = r < 0.0 ? -r : r > cs ? r - cs : 0.0;
      if (!(o <= 1e30)) return INFINITY;  // NaN or Inf
      out2 += o * o;
    }
    return static_cast<float>(sqrt(out2));
  }

  // Absolute storage (CPU, double): wrap, bin, and derive rel from the domain origin.
  PSPH_HD void bin_absolute(uint32_t i) const {
    double x[D];
    Real r[D];
    for (int d = 0; d < D; ++d) x[d] = p.pos[d][i];
    bin_point(p.grid, x, Tag::is_wall(p.tag[i]), p.key[i], r);
    for (int d = 0; d < D; ++d) {
      p.pos[d][i] = x[d];
      p.xr[i].c[d] = r[d];
    }
  }
};

// Before the sort (CellGrid::x_bits > 0): each key gains its particle's place along x in its cell below
// it, which the sort orders by and then drops (sort_cells' sub_bits).
template <int D, class Real>
struct XOrderKeyFunctor {
  ParticleView<D, Real> p;

  PSPH_HD void operator()(uint32_t i) const { p.key[i] = p.grid.x_ordered_key(p.key[i], p.xr[i].c[0]); }
};

}  // namespace porosph
