#pragma once
// 1/r^2 of second-derivative operators (viscosity, diffusion) is regularised as 1/max(r^2, eta^2),
// eta^2 = 0.01 h^2, rather than the seed's 1/(r^2 + eta^2): both stay finite as r -> 0, but the additive
// form weakens every pair, by about 1.5 % in the lattice sum of the Laplacian at h = 1.5 dp, which shows
// up directly as a viscosity or diffusivity error.
#include "core/hd.hpp"

namespace porosph {

// Their pair weight (r_ij . grad_i W_ij) / max(r_ij^2, eta^2), with grad_i W_ij = f r_ij: f min(r^2/eta^2, 1),
// the same value with no division per pair (a reciprocal fewer per pair on the GPU). laplacian_factor is the
// weight without f, for a pair that multiplies several terms by f at once.
template <class Real>
PSPH_HD Real laplacian_factor(Real r2, Real inv_eta2) {
  const Real s = r2 * inv_eta2;
  return s < Real(1) ? s : Real(1);
}
template <class Real>
PSPH_HD Real laplacian_weight(Real f, Real r2, Real inv_eta2) {
  return f * laplacian_factor(r2, inv_eta2);
}

}  // namespace porosph
