#pragma once
// XSPH position correction (Monaghan 1989; PHYSICS.md §2):
//   dr_i/dt = v_i + eps sum_j (m_j / rhobar_ij) v_ji W_ij,  rhobar_ij = (rho_i + rho_j)/2.
// Coefficient of v_ji.
#include "core/hd.hpp"

namespace porosph {

template <class Real>
PSPH_HD Real xsph_pair(Real eps, Real m_j, Real rho_i, Real rho_j, Real w_ij) {
  return eps * m_j * w_ij / (Real(0.5) * (rho_i + rho_j));
}

}  // namespace porosph
