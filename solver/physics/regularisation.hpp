#pragma once
// 1/r^2 of second-derivative operators (viscosity, diffusion) is regularised as 1/max(r^2, eta^2),
// eta^2 = 0.01 h^2, rather than the seed's 1/(r^2 + eta^2): both stay finite as r -> 0, but the additive
// form weakens every pair, by about 1.5 % in the lattice sum of the Laplacian at h = 1.5 dp, which shows
// up directly as a viscosity or diffusivity error.
#include "core/hd.hpp"

namespace porosph {

template <class Real>
PSPH_HD Real regularised_r2(Real r2, Real eta2) {
  return r2 > eta2 ? r2 : eta2;
}

}  // namespace porosph
