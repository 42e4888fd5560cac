#pragma once
// Density diffusion ("delta-SPH") in the continuity equation, Molteni & Colagrossi 2009:
//   drho_i/dt += delta h c0 * 2 sum_j (m_j/rho_j) (rho_i - rho_j) (r_ij . grad_i W_ij) / max(r_ij^2, eta^2)
// i.e. delta h c0 times the Brookshaw (1985) SPH Laplacian of rho. Applied between fluid particles.
#include "physics/regularisation.hpp"

namespace porosph {

enum class DensityDiffusion : int { none = 0, molteni = 1 };

// weight: laplacian_weight (physics/regularisation.hpp).
template <class Real>
PSPH_HD Real density_diffusion_pair(Real delta_h_c0, Real m_j, Real rho_i, Real rho_j, Real weight) {
  return delta_h_c0 * Real(2) * (m_j / rho_j) * (rho_i - rho_j) * weight;
}

}  // namespace porosph
