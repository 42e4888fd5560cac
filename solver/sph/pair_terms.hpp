#pragma once
// The pair sums of one fluid particle i: continuity (PHYSICS.md §2, §3) with density diffusion, and
// momentum (pressure, laminar and artificial viscosity) with XSPH. The state of i is loaded once; each
// neighbour j adds its terms. The passes (sph/passes.hpp) decide which sums a sweep accumulates; each
// term's formula lives in physics/.
#include "physics/xsph.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct PairTerms {
  using V = Vec<Real, D>;
  using PV = ParticleView<D, Real>;

  const ParticleView<D, Real>& p;
  const SphParams<D, Real>& s;
  uint32_t i;
  const PhaseParams<Real>& ph_i;
  V vi;
  Real rho_i, p_i, c_i, mu_i;

  PSPH_HD PairTerms(const ParticleView<D, Real>& p_, const SphParams<D, Real>& s_, uint32_t i_)
      : p(p_), s(s_), i(i_), ph_i(s_.phase[Tag::phase(p_.tag[i_])]) {
    vi = PV::load(p.vel, i);
    rho_i = p.rho[i];
    p_i = p.pressure[i];
    c_i = ph_i.eos.c0;
    mu_i = rho_i * ph_i.nu;
  }

  // drho_i/dt contribution of neighbour j at r_ij (r2 = |r_ij|^2, f: grad_i W_ij = f r_ij).
  PSPH_HD void continuity(uint32_t j, uint32_t tj, const V& rij, Real r2, Real f, Real& drho) const {
    const bool j_fluid = Tag::is_fluid(tj);
    const Real m_j = read_only(p.mass + j);
    const Real rho_j = read_only(p.rho + j);
    // A wall enters with its prescribed velocity: no penetration, whatever its ghost velocity is.
    const V vj = j_fluid ? PV::load_ro(p.vel, j) : s.group[Tag::group(tj)].velocity;
    drho += continuity_pair(s.continuity_form, m_j, rho_i, rho_j) * f * dot(vi - vj, rij);
    if (j_fluid && s.density_diffusion == DensityDiffusion::molteni)
      drho += density_diffusion_pair(s.delta_h_c0, m_j, rho_i, rho_j, r2 * f, r2, s.eta2);
  }

  // dv_i/dt contribution (acc) and XSPH correction (xs) of neighbour j.
  PSPH_HD void momentum(uint32_t j, uint32_t tj, const V& rij, Real r2, Real f, V& acc, V& xs) const {
    const bool j_fluid = Tag::is_fluid(tj);
    const PhaseParams<Real>& ph_j = s.phase[Tag::phase(tj)];
    const Real rho_j = read_only(p.rho + j);
    const Real m_j = read_only(p.mass + j);
    const V vij = vi - PV::load_ro(p.vel, j);  // a wall carries its ghost velocity here
    Real coef = pressure_pair(s.pressure_form, m_j, p_i, read_only(p.pressure + j), rho_i, rho_j);
    if (s.artificial)
      coef += artificial_viscosity_pair(s.artificial_alpha, s.h, m_j, c_i, ph_j.eos.c0, rho_i, rho_j, dot(vij, rij), r2,
                                        s.eta2);
    acc += rij * (coef * f);
    if (s.laminar) {
      const Real mu_j = rho_j * (j_fluid ? ph_j.nu : ph_i.nu);
      acc += vij * laminar_viscosity_pair(m_j, mu_i, mu_j, rho_i, rho_j, r2 * f, r2, s.eta2);
    }
    if (s.xsph && j_fluid) xs -= vij * xsph_pair(s.xsph_eps, m_j, rho_i, rho_j, s.kernel.w(r2));
  }
};

}  // namespace porosph
