#pragma once
// Pair terms of the continuity equation (PHYSICS.md §2, §3): the coefficient of v_ij . grad_i W_ij.
#include "core/hd.hpp"

namespace porosph {

enum class ContinuityForm : int {
  standard = 0,    // drho_i/dt = sum_j m_j v_ij . grad_i W_ij
  colagrossi = 1,  // drho_i/dt = rho_i sum_j (m_j / rho_j) v_ij . grad_i W_ij (multiphase)
};

template <class Real>
PSPH_HD Real continuity_pair(ContinuityForm form, Real m_j, Real rho_i, Real rho_j) {
  if (form == ContinuityForm::colagrossi) return rho_i * m_j / rho_j;
  return m_j;
}

}  // namespace porosph
