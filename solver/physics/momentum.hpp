#pragma once
// Pair terms of the momentum equation (PHYSICS.md §2, §3). Each returns the scalar that multiplies a
// vector (grad_i W_ij or v_ij) in dv_i/dt; the interaction loop sums them.
#include "physics/regularisation.hpp"

namespace porosph {

enum class PressureForm : int {
  symmetric = 0,   // Monaghan 1992: -m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij
  colagrossi = 1,  // Colagrossi & Landrini 2003: -m_j (P_i + P_j)/(rho_i rho_j) grad_i W_ij
};

// What the pressure pair needs of particle i, made once per particle: P_i/rho_i^2 inside the pair
// function cost every pair a reciprocal on the GPU, which nvcc did not move out of the neighbour loop.
template <class Real>
struct PressureOfI {
  Real p, rho, p_over_rho2;
};
template <class Real>
PSPH_HD PressureOfI<Real> pressure_of_i(Real p_i, Real rho_i) {
  return {p_i, rho_i, p_i / (rho_i * rho_i)};
}

// Coefficient of grad_i W_ij (already negative for repulsion).
template <class Real>
PSPH_HD Real pressure_pair(PressureForm form, Real m_j, const PressureOfI<Real>& i, Real p_j, Real rho_j) {
  if (form == PressureForm::colagrossi) return -m_j * (i.p + p_j) / (i.rho * rho_j);
  // P_j/rho_j^2 through 1/rho_j: on the GPU that reciprocal is also the density diffusion's m_j/rho_j, and
  // the CPU still pays one division.
  const Real inv_rho_j = Real(1) / rho_j;
  return -m_j * (i.p_over_rho2 + p_j * inv_rho_j * inv_rho_j);
}

// Morris, Fox & Zhu 1997, eq. (8), with mu = rho nu per particle:
//   dv_i/dt += m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad_i W_ij) / max(r_ij^2, eta^2) v_ij
// For one phase this is the seed's 4 nu / (rho_i + rho_j) form to first order in the density spread.
// Coefficient of v_ij; weight: laplacian_weight (physics/regularisation.hpp).
template <class Real>
PSPH_HD Real laminar_viscosity_pair(Real m_j, Real mu_i, Real mu_j, Real rho_i, Real rho_j, Real weight) {
  return m_j * (mu_i + mu_j) / (rho_i * rho_j) * weight;
}

// Interface viscosity between particles of different viscosity: the Morris pair carries mu_i + mu_j,
// an arithmetic mean, which overstates the stress across a layer boundary. The harmonic option gives
// each of the two the value 2 mu_i mu_j / (mu_i + mu_j) (their sum 4 mu_i mu_j / (mu_i + mu_j)), the
// series conductance of two layers, as Cleary & Monaghan 1999 (J. Comput. Phys. 148, 227) do for heat
// conduction; for equal viscosities both means agree.
template <class Real>
PSPH_HD Real harmonic_viscosity(Real mu_i, Real mu_j) {
  const Real sum = mu_i + mu_j;
  return sum > Real(0) ? Real(2) * mu_i * mu_j / sum : Real(0);
}

// An imposed mean pressure gradient G (a periodic channel driven by p0 - pL): dv_i/dt += -G / rho_i.
// Unlike a body acceleration, the force per unit volume is the same in every phase.
template <class Real>
PSPH_HD Real driving_pressure_coefficient(Real rho_i) {
  return Real(-1) / rho_i;
}

// Monaghan 1992 artificial viscosity:
//   Pi_ij = -alpha cbar mu_ij / rhobar, mu_ij = h v_ij.r_ij / (r_ij^2 + eta^2), only when v_ij.r_ij < 0.
// Coefficient of grad_i W_ij: -m_j Pi_ij.
template <class Real>
PSPH_HD Real artificial_viscosity_pair(Real alpha, Real h, Real m_j, Real c_i, Real c_j, Real rho_i, Real rho_j,
                                       Real v_dot_r, Real r2, Real eta2) {
  // Zero for receding pairs by a select, not an early return: a warp whose lanes disagree would run
  // both sides of the branch and reconverge.
  const Real approach = v_dot_r < Real(0) ? v_dot_r : Real(0);
  // One division, and the halves of cbar and rhobar cancel: -m_j Pi_ij = m_j alpha (c_i + c_j) h v.r /
  // ((r^2 + eta^2)(rho_i + rho_j)) (a reciprocal and a product fewer per pair on the GPU).
  return m_j * alpha * (c_i + c_j) * h * approach / ((r2 + eta2) * (rho_i + rho_j));
}

}  // namespace porosph
