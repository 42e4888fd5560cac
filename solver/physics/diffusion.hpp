#pragma once
// Fickian diffusion of a species between fluid particles (PHYSICS.md §4), in the conservative symmetric
// pair form of Tartakovsky et al. 2007 (J. Comput. Phys. 222, 654, eq. 20; after Cleary & Monaghan 1999):
//   dC_i/dt = (V_i / V0_i) sum_j V_j D_ij (C_i - C_j) (r_ij . grad_i W_ij) / max(r_ij^2, eta^2)
// V = m/rho is the particle's volume and V0 = m/rho0 its reference volume, which is constant in time
// (with miscibility m and rho0 change together). The pair weight V0_i dC_i/dt = V_i V_j D_ij (...) is
// symmetric in i and j while C_i - C_j is antisymmetric, so sum_i V0_i C_i (the species amount) is
// conserved to round-off whatever the particle masses and densities. For one phase D_ij = 2D and the
// sum is Brookshaw's (1985) Laplacian, D times the Laplacian of C.
//
// D_ij, twice the pair's diffusivity, from the two particles' diffusivities (they differ across phases):
//   arithmetic  D_i + D_j                 the seed's (m_j rho_i D_i + m_i rho_j D_j)/(rho_i rho_j) weighting,
//                                         which is V_j (D_i + D_j) for equal masses and densities
//   harmonic    4 D_i D_j / (D_i + D_j)   the series conductance of the two halves of the pair (Cleary &
//                                         Monaghan 1999): continuous flux across a jump in D
#include "physics/regularisation.hpp"

namespace porosph {

enum class PairAverage : int { arithmetic = 0, harmonic = 1 };

// D_ij (twice the pair diffusivity).
template <class Real>
PSPH_HD Real pair_diffusivity(PairAverage avg, Real d_i, Real d_j) {
  if (avg == PairAverage::arithmetic) return d_i + d_j;
  const Real sum = d_i + d_j;
  return sum > Real(0) ? Real(4) * d_i * d_j / sum : Real(0);
}

// The geometric factor shared by every species of one pair: V_j (r_ij . grad_i W_ij) / max(r_ij^2, eta^2)
// (negative: C_i - C_j > 0 lowers C_i); weight: laplacian_weight (physics/regularisation.hpp).
template <class Real>
PSPH_HD Real diffusion_pair_geometry(Real vol_j, Real weight) {
  return vol_j * weight;
}

// Pair contribution to dC_i/dt before the factor V_i / V0_i that the sum over j takes once.
template <class Real>
PSPH_HD Real diffusion_pair(Real d_ij, Real geometry, Real c_i, Real c_j) {
  return d_ij * geometry * (c_i - c_j);
}

}  // namespace porosph
