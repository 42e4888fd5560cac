#pragma once
// The pair sums of one fluid particle i: continuity (PHYSICS.md §2, §3) with density diffusion, and
// momentum (pressure, laminar and artificial viscosity, Tartakovsky-Meakin pairwise forces) with XSPH
// and the particle-shifting sums. The state of i is loaded once; each neighbour j adds its terms. The
// passes (sph/passes.hpp) decide which sums a sweep accumulates; each term's formula lives in physics/.
#include "physics/pairwise_force.hpp"
#include "physics/shifting.hpp"
#include "physics/wall_adami.hpp"
#include "physics/xsph.hpp"
#include "sph/pair_kernel.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct PairTerms {
  using V = Vec<Real, D>;
  using PV = ParticleView<D, Real>;

  const ParticleView<D, Real>& p;
  const SphParams<D, Real>& s;
  uint32_t i, phase_i;
  const PhaseParams<Real>& ph_i;
  V vi;
  Real rho_i, p_i, c_i, mu_i, h_i, inv_m_i;

  PSPH_HD PairTerms(const ParticleView<D, Real>& p_, const SphParams<D, Real>& s_, uint32_t i_)
      : p(p_), s(s_), i(i_), phase_i(Tag::phase(p_.tag[i_])), ph_i(s_.phase[phase_i]) {
    vi = PV::load(p.vel, i);
    rho_i = p.rho[i];
    p_i = p.pressure[i];
    c_i = ph_i.eos.c0;
    mu_i = rho_i * ph_i.nu;
    h_i = s.mp.variable_h ? p.hsml[i] : s.h;
    inv_m_i = s.mp.pairwise ? Real(1) / p.mass[i] : Real(0);
  }

  PSPH_HD PairKernel<D, Real> kernel(uint32_t j, Real r2) const { return pair_kernel(s, h_i, p.hsml, j, r2); }

  // Mass and density of neighbour j as i sees them: a wall of another phase acts as i's phase.
  PSPH_HD void neighbour_mass_density(uint32_t j, uint32_t tj, bool j_fluid, Real& m_j, Real& rho_j) const {
    m_j = read_only(p.mass + j);
    rho_j = read_only(p.rho + j);
    if (!j_fluid && s.mp.multiphase_walls) {
      const uint32_t phase_w = Tag::phase(tj);
      if (phase_w != phase_i) wall_as_phase(ph_i.eos, s.phase[phase_w].eos, read_only(p.pressure + j), m_j, rho_j);
    }
  }

  // drho_i/dt contribution of neighbour j at r_ij (r2 = |r_ij|^2, k.f: grad_i W_ij = k.f r_ij).
  PSPH_HD void continuity(uint32_t j, uint32_t tj, const V& rij, Real r2, const PairKernel<D, Real>& k,
                          Real& drho) const {
    const bool j_fluid = Tag::is_fluid(tj);
    Real m_j, rho_j;
    neighbour_mass_density(j, tj, j_fluid, m_j, rho_j);
    // A wall enters with its prescribed velocity: no penetration, whatever its ghost velocity is.
    const V vj = j_fluid ? PV::load_ro(p.vel, j) : s.group[Tag::group(tj)].velocity;
    drho += continuity_pair(s.continuity_form, m_j, rho_i, rho_j) * k.f * dot(vi - vj, rij);
    // Density diffusion only within a phase: across an interface rho_i - rho_j is the density ratio, not noise.
    if (j_fluid && s.density_diffusion == DensityDiffusion::molteni && Tag::phase(tj) == phase_i) {
      const Real delta_h_c0 = s.mp.variable_h ? s.delta_h_c0 * k.w.h / s.h : s.delta_h_c0;
      drho += density_diffusion_pair(delta_h_c0, m_j, rho_i, rho_j, r2 * k.f, r2, k.eta2);
    }
  }

  // dv_i/dt contribution (acc), XSPH correction (xs) and shifting sums (sh) of neighbour j.
  PSPH_HD void momentum(uint32_t j, uint32_t tj, const V& rij, Real r2, const PairKernel<D, Real>& k, V& acc, V& xs,
                        ShiftingSums<Real, D>& sh) const {
    const bool j_fluid = Tag::is_fluid(tj);
    // a wall acts as i's phase (sound speed and viscosity too)
    const PhaseParams<Real>& ph_j = j_fluid ? s.phase[Tag::phase(tj)] : ph_i;
    Real m_j, rho_j;
    neighbour_mass_density(j, tj, j_fluid, m_j, rho_j);
    const V vij = vi - PV::load_ro(p.vel, j);  // a wall carries its ghost velocity here
    Real coef = pressure_pair(s.pressure_form, m_j, p_i, read_only(p.pressure + j), rho_i, rho_j);
    if (s.artificial)
      coef += artificial_viscosity_pair(s.artificial_alpha, k.w.h, m_j, c_i, ph_j.eos.c0, rho_i, rho_j, dot(vij, rij),
                                        r2, k.eta2);
    acc += rij * (coef * k.f);
    if (s.laminar) {
      Real mu_a = mu_i, mu_b = rho_j * ph_j.nu;
      if (s.mp.harmonic_viscosity) mu_a = mu_b = harmonic_viscosity(mu_a, mu_b);
      acc += vij * laminar_viscosity_pair(m_j, mu_a, mu_b, rho_i, rho_j, r2 * k.f, r2, k.eta2);
    }
    if (s.xsph && j_fluid) xs -= vij * xsph_pair(s.xsph_eps, m_j, rho_i, rho_j, k.w.w(r2));
    if (s.mp.pairwise) {
      const Real s_ij = j_fluid ? s.mp.s_fluid[phase_i][Tag::phase(tj)] : s.mp.s_wall[phase_i][Tag::group(tj)];
      if (s_ij != Real(0)) acc += rij * pairwise_force_pair(s_ij, r2, Real(0.5) * k.w.inv_h, inv_m_i);
    }
    if (s.mp.shifting) sh.add(m_j / rho_j, k.f, rij, r2, j_fluid && Tag::phase(tj) != phase_i);
  }
};

}  // namespace porosph
