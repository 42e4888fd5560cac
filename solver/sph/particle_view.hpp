#pragma once
// Raw, non-owning pointers to a backend's particle arrays. Functors hold one by value; the backend that
// owns the memory fills it in. What a pair sweep reads of a neighbour is packed four values to a slot
// (core/lanes4.hpp): position with density, velocity with pressure.
#include "core/lanes4.hpp"
#include "neighbours/cell_grid.hpp"

namespace porosph {

template <int D, class Real>
struct ParticleView {
  using V = Vec<Real, D>;
  using L4 = Lanes4<Real>;

  uint32_t n = 0;
  double* pos[D];  // authoritative positions, double (CPU backend only; null with cell-relative storage)
  L4* xr;          // lanes 0..D-1: position relative to its cell corner (or the domain origin); lane 3: density
  L4* vp;          // lanes 0..D-1: velocity (walls: ghost velocity after the wall pass); lane 3: pressure
  L4* ad;          // lanes 0..D-1: dv/dt of the last interaction pass; lane 3: drho/dt (scratch while re-sorting)
  Real* xsph[D];   // XSPH velocity correction (null unless XSPH is on)
  Real* shift[D];  // shifting displacement per unit time (null unless shifting is on)
  Real* hsml;      // smoothing length (null unless it is adaptive)
  Real* mass;
  Real mass0 = Real(0);        // every particle's mass where all are one and stay so, else 0 (sph/term_set.hpp)
  Real* ref_volume;            // V0 = m/rho0, constant per particle, when a species is miscible (else null: phase rho0)
  uint32_t* tag;               // Tag: kind, phase, group
  uint32_t* key;               // cell key (sorted)
  uint32_t* id;                // stable particle id
  const uint32_t* cell_begin;  // particles of sort key k: [cell_begin[k], cell_begin[k + 1])
  CellGrid<D, Real> grid;

  PSPH_HD V rel(uint32_t i) const { return xr[i].template head<D>(); }
  PSPH_HD Real rho(uint32_t i) const { return xr[i].c[3]; }
  PSPH_HD V vel(uint32_t i) const { return vp[i].template head<D>(); }
  PSPH_HD V acc(uint32_t i) const { return ad[i].template head<D>(); }
  PSPH_HD Real drho(uint32_t i) const { return ad[i].c[3]; }

  PSPH_HD void set_rho(uint32_t i, Real r) const { xr[i].c[3] = r; }
  PSPH_HD void set_vel(uint32_t i, const V& v) const {
    for (int d = 0; d < D; ++d) vp[i].c[d] = v[d];
  }
  PSPH_HD void set_pressure(uint32_t i, Real p) const { vp[i].c[3] = p; }
  PSPH_HD void set_acc(uint32_t i, const V& a) const {
    for (int d = 0; d < D; ++d) ad[i].c[d] = a[d];
  }
  PSPH_HD void set_drho(uint32_t i, Real r) const { ad[i].c[3] = r; }

  // Moves particle i by dr along d in whichever storage holds its position.
  PSPH_HD void displace(uint32_t i, int d, double dr) const {
    if (grid.cell_relative)
      xr[i].c[d] += static_cast<Real>(dr);
    else
      pos[d][i] += dr;
  }

  PSPH_HD static V load(Real* const a[D], uint32_t i) {
    V v;
    for (int d = 0; d < D; ++d) v[d] = a[d][i];
    return v;
  }
  PSPH_HD static void store(Real* const a[D], uint32_t i, const V& v) {
    for (int d = 0; d < D; ++d) a[d][i] = v[d];
  }
};

}  // namespace porosph
