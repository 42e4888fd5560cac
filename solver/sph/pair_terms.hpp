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
#include "sph/term_set.hpp"

namespace porosph {

// What a fluid particle's sums read of neighbour j, loaded once per pair: its density comes with its
// position (for_each_neighbour_within), velocity and pressure in one slot, then tag and mass (not in a
// sweep built for a fixed set).
template <int D, class Real>
struct Neighbour {
  uint32_t tag;
  bool fluid;
  Real m, rho;  // as i sees them (a wall of another phase acts as i's phase)
  Real p;
  Vec<Real, D> v;  // a wall's ghost velocity
};

// T: the terms this sweep is built for (sph/term_set.hpp). A switch that T fixes is a constant and the
// terms it turns off are compiled out: fewer instructions and registers, so more warps in flight.
template <int D, class Real, TermSet T = TermSet::any>
struct PairTerms {
  using V = Vec<Real, D>;

  const ParticleView<D, Real>& p;
  const SphParams<D, Real>& s;
  uint32_t i, phase_i;
  const PhaseParams<Real>& ph_i;
  V vi;
  Real rho_i, c_i, mu_i, h_i, inv_m_i;
  PressureOfI<Real> pressure_i;  // P_i with rho_i
  uint32_t fluid_end;            // a set of one phase's: the sorted particles before it are fluid, those after walls

  static constexpr TermSwitches kSet = switches_of(T);
  static constexpr bool kMultiphase = kSet.multiphase, kFixed = kSet.fixed, kOnePhase = kSet.one_phase;
  PSPH_HD bool variable_h() const { return kSet.variable_h && s.mp.variable_h; }
  PSPH_HD bool multiphase_walls() const { return kMultiphase && s.mp.multiphase_walls; }
  PSPH_HD bool harmonic_viscosity() const { return kMultiphase && s.mp.harmonic_viscosity; }
  PSPH_HD bool pairwise() const { return kMultiphase && s.mp.pairwise; }
  PSPH_HD bool shifting() const { return kMultiphase && s.mp.shifting; }
  // The flow switches: constants in a sweep built for a fixed set.
  PSPH_HD FlowSwitches flow() const {
    if constexpr (kFixed) {
      FlowSwitches f = switches_of(T).flow;
      if constexpr (kSet.artificial_from_case) f.artificial = s.artificial;
      return f;
    } else {
      return flow_switches(s);
    }
  }
  static PSPH_HD uint32_t phase_of(uint32_t tag) { return kOnePhase ? 0u : Tag::phase(tag); }

  PSPH_HD PairTerms(const ParticleView<D, Real>& p_, const SphParams<D, Real>& s_, uint32_t i_)
      : p(p_), s(s_), i(i_), phase_i(phase_of(p_.tag[i_])), ph_i(s_.phase[phase_i]) {
    const Lanes4<Real> vp = p.vp[i];
    vi = vp.template head<D>();
    rho_i = p.rho(i);
    pressure_i = pressure_of_i(vp.c[3], rho_i);
    c_i = ph_i.eos.c0;
    mu_i = rho_i * ph_i.nu;
    h_i = variable_h() ? p.hsml[i] : s.h;
    inv_m_i = pairwise() ? Real(1) / p.mass[i] : Real(0);
    fluid_end = kOnePhase ? read_only(p.cell_begin + p.grid.total_cells) : 0u;
  }

  PSPH_HD PairKernel<D, Real> kernel(uint32_t j, Real r2) const {
    return pair_kernel(s, variable_h(), h_i, p.hsml, j, r2);
  }

  // The state of neighbour j (rho_j from its position slot). A set of one phase needs no tag and no mass
  // array: it has one mass (sph/term_set.hpp), and its walls sort after its fluid (CellGrid::sort_key).
  PSPH_HD Neighbour<D, Real> neighbour(uint32_t j, Real rho_j) const {
    Neighbour<D, Real> nb;
    nb.tag = kOnePhase ? 0u : read_only(p.tag + j);
    nb.fluid = kOnePhase ? j < fluid_end : Tag::is_fluid(nb.tag);
    const auto& vp = read_only(p.vp + j);
    nb.v = vp.template head<D>();
    nb.p = vp.c[3];
    nb.m = kOnePhase ? p.mass0 : read_only(p.mass + j);
    nb.rho = rho_j;
    if (!nb.fluid && multiphase_walls()) {
      const uint32_t phase_w = Tag::phase(nb.tag);
      if (phase_w != phase_i) wall_as_phase(ph_i.eos, s.phase[phase_w].eos, nb.p, nb.m, nb.rho);
    }
    return nb;
  }

  // drho_i/dt contribution of neighbour nb at r_ij (r2 = |r_ij|^2, k.f: grad_i W_ij = k.f r_ij).
  PSPH_HD void continuity(const Neighbour<D, Real>& nb, const V& rij, Real r2, const PairKernel<D, Real>& k,
                          Real& drho) const {
    // A wall enters with its prescribed velocity: no penetration, whatever its ghost velocity is. A fluid
    // neighbour's v_ij . r_ij is the one of the momentum sums, which a fused sweep then computes once; a
    // sweep built for walls at rest loads no wall velocity.
    const V v_wall = flow().moving_walls ? s.group[Tag::group(nb.tag)].velocity : V::zero();
    const Real v_dot_r = nb.fluid ? dot(vi - nb.v, rij) : dot(vi - v_wall, rij);
    // Density diffusion only within a phase: across an interface rho_i - rho_j is the density ratio, not noise.
    // Computed for every neighbour and selected, not branched on: a warp's lanes see walls and fluid mixed.
    Real dd_over_f = Real(0);
    if (flow().density_diffusion != DensityDiffusion::none) {
      const Real delta_h_c0 = variable_h() ? s.delta_h_c0 * k.w.h / s.h : s.delta_h_c0;
      const Real difference = flow().density_diffusion == DensityDiffusion::fourtakas
                                  ? dynamic_density_difference(rho_i, nb.rho, s.hydrostatic_gradient[phase_i], rij)
                                  : density_difference(rho_i, nb.rho);
      // Linear in its Laplacian weight f min(r^2/eta^2, 1), as the continuity term is in f.
      const Real dd = density_diffusion_pair(delta_h_c0, nb.m, nb.rho, difference, laplacian_factor(r2, k.inv_eta2));
      dd_over_f = nb.fluid && phase_of(nb.tag) == phase_i ? dd : Real(0);
    }
    // One product by f for both terms (two fewer per pair on the GPU), in one expression: nvcc then fuses
    // m_j v.r + diffusion into one FFMA in every sweep. With the diffusion added in its own statement under
    // the switch's branch, a generic sweep did not fuse them where a fixed set did, and the two no longer
    // gave the same sums (TermSets/cuda, bench/RESULTS.md 2026-12-24).
    drho += k.f * (continuity_pair(flow().continuity, nb.m, rho_i, nb.rho) * v_dot_r + dd_over_f);
  }

  // dv_i/dt contribution (acc), XSPH correction (xs) and shifting sums (sh) of neighbour nb.
  PSPH_HD void momentum(const Neighbour<D, Real>& nb, const V& rij, Real r2, const PairKernel<D, Real>& k, V& acc,
                        V& xs, ShiftingSums<Real, D>& sh) const {
    // a wall acts as i's phase (sound speed and viscosity too)
    const PhaseParams<Real>& ph_j = nb.fluid ? s.phase[phase_of(nb.tag)] : ph_i;
    const Real m_j = nb.m, rho_j = nb.rho;
    const V vij = vi - nb.v;  // a wall carries its ghost velocity here
    Real coef = pressure_pair(flow().pressure, m_j, pressure_i, nb.p, rho_j);
    if (flow().artificial)
      coef += artificial_viscosity_pair(s.artificial_alpha, k.w.h, m_j, c_i, ph_j.eos.c0, rho_i, rho_j, dot(vij, rij),
                                        r2, k.eta2);
    acc += rij * (coef * k.f);
    if (flow().laminar) {
      Real mu_a = mu_i, mu_b = rho_j * ph_j.nu;
      if (harmonic_viscosity()) mu_a = mu_b = porosph::harmonic_viscosity(mu_a, mu_b);
      acc += vij * laminar_viscosity_pair(m_j, mu_a, mu_b, rho_i, rho_j, laplacian_weight(k.f, r2, k.inv_eta2));
    }
    if (flow().xsph && nb.fluid) xs -= vij * xsph_pair(s.xsph_eps, m_j, rho_i, rho_j, k.w.w(r2));
    if (pairwise()) {
      const Real s_ij = nb.fluid ? s.mp.s_fluid[phase_i][Tag::phase(nb.tag)] : s.mp.s_wall[phase_i][Tag::group(nb.tag)];
      if (s_ij != Real(0)) acc += rij * pairwise_force_pair(s_ij, r2, Real(0.5) * k.w.inv_h, inv_m_i);
    }
    if (shifting()) sh.add(m_j / rho_j, k.f, rij, r2, nb.fluid && Tag::phase(nb.tag) != phase_i);
  }
};

}  // namespace porosph
