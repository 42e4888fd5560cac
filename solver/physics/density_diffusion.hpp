#pragma once
// Density diffusion ("delta-SPH") in the continuity equation, Molteni & Colagrossi 2009:
//   drho_i/dt += delta h c0 * 2 sum_j (m_j/rho_j) (rho_i - rho_j) (r_ij . grad_i W_ij) / max(r_ij^2, eta^2)
// i.e. delta h c0 times the Brookshaw (1985) SPH Laplacian of rho. Applied between fluid particles.
//
// Fourtakas et al. 2019 take the hydrostatic part out of rho_i - rho_j: a fluid at rest under gravity
// has a density gradient rho0 g / c0^2, which Molteni's term leaves alone only where a particle's
// neighbourhood is complete. At a free surface or next to a wall (walls are not in the sum) it diffuses
// that gradient away, and the fluid there drifts from the hydrostatic pressure.
#include "core/vec.hpp"
#include "physics/regularisation.hpp"

namespace porosph {

enum class DensityDiffusion : int { none = 0, molteni = 1, fourtakas = 2 };

// rho_i - rho_j as Molteni's term sees it: the whole difference.
template <class Real>
PSPH_HD Real density_difference(Real rho_i, Real rho_j) {
  return rho_i - rho_j;
}

// Fourtakas' dynamic part rho_i - rho_j - (rho^H_i - rho^H_j), the hydrostatic difference taken at the
// linear slope grad rho^H = rho0 g / c0^2 (hydrostatic_gradient). Fourtakas' own form raises
// 1 + rho0 g z_ij / B to 1/gamma, i.e. the profile below a free surface over the pair's height alone;
// over |z_ij| < 2h that is the same slope to a part in B / (rho0 g h), for no pow per pair.
template <class Real, int D>
PSPH_HD Real dynamic_density_difference(Real rho_i, Real rho_j, const Vec<Real, D>& hydrostatic_gradient,
                                        const Vec<Real, D>& rij) {
  return rho_i - rho_j - dot(hydrostatic_gradient, rij);
}

// difference: density_difference or dynamic_density_difference; weight: laplacian_weight
// (physics/regularisation.hpp), or laplacian_factor for the term divided by the kernel's f.
template <class Real>
PSPH_HD Real density_diffusion_pair(Real delta_h_c0, Real m_j, Real rho_j, Real difference, Real weight) {
  // 2 delta h c0 m_j first: one constant in a sweep for particles of one mass, then one product by the
  // 1/rho_j that the pressure term already has (a product fewer per pair on the GPU).
  return Real(2) * delta_h_c0 * m_j / rho_j * difference * weight;
}

}  // namespace porosph
