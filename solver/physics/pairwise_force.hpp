#pragma once
// Pairwise inter-particle force for surface tension and wettability (Tartakovsky & Meakin 2005,
// Phys. Rev. E 72, 026301; Tartakovsky & Meakin 2006, Adv. Water Resour. 29, 1464):
//   F_ij = s_ij cos(1.5 pi |r_ij| / R) r_ij / |r_ij|   for |r_ij| <= R, else 0,
// added to the momentum equation as (1/m_i) sum_j F_ij (PHYSICS.md §5).
//
// Reading of the range R: Tartakovsky & Meakin write cos(1.5 pi r / h) with h their kernel's support
// radius, so the force is repulsive for r < R/3, attractive for R/3 < r < R, and vanishes continuously at
// r = R (cos(1.5 pi) = 0). The seed prints cos(1.5 pi r / (3h)) cut at r = 2h, which taken literally
// ends at its strongest attraction (cos(pi) = -1) and jumps to zero there; we read it as the same force
// with R = the kernel support 2h (with a variable smoothing length, 2 h_ij of the pair).
// s_ij is a force (N in 3D, N/m per unit depth in 2D); F_ij = -F_ji for a symmetric s, so momentum is
// conserved pair by pair.
#include "core/hd.hpp"

namespace porosph {

// Coefficient of r_ij in dv_i/dt: s_ij cos(1.5 pi r / R) / (r m_i). r2 = |r_ij|^2 > 0.
template <class Real>
PSPH_HD Real pairwise_force_pair(Real s_ij, Real r2, Real inv_range, Real inv_m_i) {
  const Real r = sqrt_of(r2);
  const Real q = r * inv_range;
  if (q >= Real(1) || r <= Real(0)) return Real(0);
  return s_ij * cos_of(Real(4.71238898038468985769) * q) * inv_m_i / r;  // 1.5 pi
}

}  // namespace porosph
