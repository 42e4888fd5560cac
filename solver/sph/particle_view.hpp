#pragma once
// Raw, non-owning pointers to a backend's particle arrays (structure of arrays). Functors hold one by
// value; the backend that owns the memory fills it in.
#include "neighbours/cell_grid.hpp"

namespace porosph {

template <int D, class Real>
struct ParticleView {
  uint32_t n = 0;
  double* pos[D];  // authoritative positions, double on every backend
  Real* rel[D];    // position relative to the corner of its cell, in working precision
  Real* vel[D];    // fluid: velocity; wall: ghost velocity after the wall pass
  Real* acc[D];    // dv/dt from the last interaction pass
  Real* xsph[D];   // XSPH velocity correction (null unless XSPH is on)
  Real* shift[D];  // shifting displacement per unit time (null unless shifting is on)
  Real* hsml;      // smoothing length (null unless it is adaptive)
  Real* rho;
  Real* pressure;  // from the wall pass: EOS of the fluid, Adami pressure of walls
  Real* drho;      // drho/dt from the last interaction pass
  Real* mass;
  Real* ref_volume;  // V0 = m/rho0, constant per particle, when a species is miscible (else null: phase rho0)
  uint32_t* tag;     // Tag: kind, phase, group
  uint32_t* key;     // cell key (sorted)
  uint32_t* id;      // stable particle id
  const uint32_t* cell_start;
  const uint32_t* cell_end;
  CellGrid<D, Real> grid;

  // Moves particle i by dr along d in whichever storage holds its position.
  PSPH_HD void displace(uint32_t i, int d, double dr) const {
    if (grid.cell_relative)
      rel[d][i] += static_cast<Real>(dr);
    else
      pos[d][i] += dr;
  }

  PSPH_HD static Vec<Real, D> load(Real* const a[D], uint32_t i) {
    Vec<Real, D> v;
    for (int d = 0; d < D; ++d) v[d] = a[d][i];
    return v;
  }
  // A neighbour's vector (read-only during the sweep).
  PSPH_HD static Vec<Real, D> load_ro(Real* const a[D], uint32_t j) {
    Vec<Real, D> v;
    for (int d = 0; d < D; ++d) v[d] = read_only(a[d] + j);
    return v;
  }
  PSPH_HD static void store(Real* const a[D], uint32_t i, const Vec<Real, D>& v) {
    for (int d = 0; d < D; ++d) a[d][i] = v[d];
  }
};

}  // namespace porosph
