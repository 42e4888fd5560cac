#pragma once
// Adaptive smoothing length (Sigalotti, Lopez, Donoso, Sira & Klapp 2006, J. Comput. Phys. 212, 124,
// after Silverman's adaptive kernel estimation; PHYSICS.md §5):
//   h_a = lambda_a h0,  lambda_a = k (rho~_a / g)^(-eps),  log g = (1/N) sum_b log rho~_b,
// with rho~ a pilot estimate made with the fixed h0, k = 1 and eps = 0.5 by default.
//
// The pilot used here is the reference-volume number density n~_a = sum_b (m_b / rho0_b) W(r_ab, h0)
// (self term included), i.e. rho~_a / rho0 for a single phase of equal masses, where it is exactly
// Sigalotti's estimate (the mass cancels in rho~_a / g). With several phases of one particle spacing the
// mass density jumps by the density ratio at an interface while the spacing does not; a literal rho~
// would shrink h in the water of a 1000:1 case by sqrt(1000), leaving no neighbours. The ratio is clamped
// to [lambda_min, lambda_max], and pairs use the symmetric h_ij = (h_i + h_j) / 2, so every pair term
// stays antisymmetric (momentum and mass conservation are unchanged).
#include "core/hd.hpp"

namespace porosph {

template <class Real>
PSPH_HD Real adaptive_smoothing_length(Real h0, Real k, Real eps, Real log_pilot, Real log_mean, Real lambda_min,
                                       Real lambda_max) {
  Real lambda = k * exp_of(-eps * (log_pilot - log_mean));
  lambda = lambda < lambda_min ? lambda_min : lambda;
  lambda = lambda > lambda_max ? lambda_max : lambda;
  return lambda * h0;
}

template <class Real>
PSPH_HD Real pair_smoothing_length(Real h_i, Real h_j) {
  return Real(0.5) * (h_i + h_j);
}

}  // namespace porosph
