#pragma once
// Particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231, 1499; Skillen, Lind, Stansby
// & Rogers 2013, Comput. Methods Appl. Mech. Engrg. 265, 163; PHYSICS.md §5):
//   grad C_i = sum_j (m_j/rho_j) grad_i W_ij,   dr_i = -A h |u_i| dt grad C_i
// (Skillen's velocity-scaled diffusion coefficient D = A h |u_i| dt), added to the position update.
// Particles move down the gradient of the particle concentration, which evens out the distribution.
//
// Corrections (switchable, both on by default):
// - free surface (Lind 2012): where div r_i = -sum_j V_j r_ij . grad_i W_ij (D in the bulk) is below a
//   threshold, the component along the surface normal n = -grad C / |grad C| is removed: such a particle
//   only moves along the surface, never out of the fluid;
// - fluid-fluid interface: the component along n = grad chi / |grad chi|, chi the volume fraction of the
//   other phases, is removed wherever another phase is within the support, so no particle is shifted
//   across an interface (which would mix the phases).
#include "core/vec.hpp"

namespace porosph {

template <class Real, int D>
struct ShiftingSums {
  using V = Vec<Real, D>;
  V grad_c = V::zero();      // sum_j V_j grad_i W_ij
  V grad_other = V::zero();  // the same over the neighbours of another phase
  Real div_r = Real(0);      // -sum_j V_j r_ij . grad_i W_ij

  // vol_j = m_j / rho_j; f: grad_i W_ij = f r_ij.
  PSPH_HD void add(Real vol_j, Real f, const V& rij, Real r2, bool other_phase) {
    const Real c = vol_j * f;
    grad_c += rij * c;
    div_r -= c * r2;
    if (other_phase) grad_other += rij * c;
  }

  // Removes from v its component along the unit vector of n (nothing when n vanishes).
  PSPH_HD static void remove_normal(V& v, const V& n) {
    const Real n2 = norm2(n);
    if (n2 <= Real(0)) return;
    v -= n * (dot(v, n) / n2);
  }

  // The shifting displacement per unit time, dr_i/dt = -A h |u_i| grad C_i, after the corrections.
  PSPH_HD V velocity(Real a_h, Real speed, Real surface_threshold, bool free_surface_fix, bool interface_fix) const {
    V u = grad_c * (-a_h * speed);
    if (free_surface_fix && div_r < surface_threshold) remove_normal(u, grad_c);
    if (interface_fix) remove_normal(u, grad_other);
    return u;
  }
};

}  // namespace porosph
