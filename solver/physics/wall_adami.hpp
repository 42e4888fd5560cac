#pragma once
// Generalised wall boundary of Adami, Hu & Adams 2012 (J. Comput. Phys. 231, 7057), eqs. (22)-(28):
// each wall particle w takes from its fluid neighbours f
//   v~_w = sum_f v_f W_wf / sum_f W_wf
//   p_w  = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf
// Its density follows from p_w through the EOS, and in viscous terms it carries the ghost velocity
// 2 v_w - v~_w, which puts a no-slip condition on the wall surface.
#include "core/vec.hpp"
#include "physics/eos.hpp"

namespace porosph {

template <class Real, int D>
struct AdamiWallSums {
  Real sum_w = Real(0);
  Real sum_pw = Real(0);
  Vec<Real, D> sum_vw = Vec<Real, D>::zero();
  Vec<Real, D> sum_rho_r_w = Vec<Real, D>::zero();

  PSPH_HD void add(Real w, Real p_f, const Vec<Real, D>& v_f, Real rho_f, const Vec<Real, D>& r_wf) {
    sum_w += w;
    sum_pw += p_f * w;
    sum_vw += v_f * w;
    sum_rho_r_w += r_wf * (rho_f * w);
  }

  // Returns whether any fluid was found; fills the wall pressure and the ghost velocity.
  PSPH_HD bool finish(const Vec<Real, D>& g_minus_aw, const Vec<Real, D>& v_wall, Real& p_w,
                      Vec<Real, D>& v_ghost) const {
    if (sum_w <= Real(0)) {
      p_w = Real(0);
      v_ghost = v_wall;
      return false;
    }
    const Real inv = Real(1) / sum_w;
    p_w = (sum_pw + dot(g_minus_aw, sum_rho_r_w)) * inv;
    v_ghost = v_wall * Real(2) - sum_vw * inv;
    return true;
  }
};

// Several phases: a wall particle stores one phase's density (its `phase` key), but towards a fluid
// particle of phase i it acts as phase i, with the same volume m_w/rho0_w and the Adami pressure p_w:
// mass m_w rho0_i/rho0_w and density EOS_i^-1(p_w). Otherwise a water-density wall would enter an air
// particle's continuity (standard form), Morris viscosity (mu_w = rho_w nu_i) and symmetric pressure
// terms a thousand times too heavy.
template <class Real>
PSPH_HD void wall_as_phase(const TaitEos<Real>& eos_i, const TaitEos<Real>& eos_w, Real p_w, Real& m_w, Real& rho_w) {
  m_w *= eos_i.rho0 * eos_w.inv_rho0;
  rho_w = eos_i.density(p_w);
}

}  // namespace porosph
