#pragma once
// The species equation (PHYSICS.md §4) for every particle: diffusion from the neighbour sweep
// (physics/diffusion.hpp) plus the reactions and decays of the particle (physics/reactions.hpp),
//   dC_s,i/dt = F_s,i(C) = (V_i / V0_i) sum_j V_j D_ij (C_s,i - C_s,j) (r_ij . grad_i W_ij)/max(r^2, eta^2) + R_s(C_i)
// Advection is the particles' own motion (Lagrangian frame), so there is no convective term.
//
// Time integration: the seed's trapezoidal ("Verlet") rule C(t+dt) = C(t) + dt/2 {dC/dt(t) + dC/dt(t+dt)},
// with dC/dt(t+dt) taken at the Euler predictor (Heun's method), in two stages over the same neighbours:
//   stage 1: C*      = C^n + dt F(C^n)                    in = C^n, out = C*,  keep = 0
//   stage 2: C^{n+1} = (C^n + C* + dt F(C*)) / 2          in = C*,  out = C^n, keep = 1/2
// Each stage reads its input of the neighbours and writes only its own particle's output. Both F are
// conservative, so sum_i V0_i C_i is conserved by the step.
//
// Walls: a fluid-wall pair is skipped (zero flux) unless the wall's group holds the species at a value
// C_w. Then, before each stage, the wall particle takes the ghost value 2 C_w - C~ with C~ the Shepard
// average of the fluid around it (SpeciesWallGhost), as Adami et al. 2012 mirror the velocity for no-slip,
// which puts C = C_w on the wall surface; after the step it shows C_w again.
#include "neighbours/neighbour_loop.hpp"
#include "physics/reactions.hpp"
#include "sph/fluid_pressure.hpp"
#include "sph/particle_view.hpp"
#include "sph/species_params.hpp"
#include "sph/sph_params.hpp"
#include "sph/step_stats.hpp"

namespace porosph {

// The reference volume V0 = m/rho0 of fluid particle i (stored with miscibility, else from its phase's rho0).
template <int D, class Real>
PSPH_HD Real reference_volume(const ParticleView<D, Real>& p, const SphParams<D, Real>& s, uint32_t i, uint32_t tag) {
  return p.ref_volume ? p.ref_volume[i] : p.mass[i] * s.phase[Tag::phase(tag)].eos.inv_rho0;
}

template <int D, class Real>
struct SpeciesStage {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  SpeciesParams<Real> sp;
  Real* in[kMaxSpecies];
  Real* out[kMaxSpecies];
  Real dt, keep;  // out = keep out + (1 - keep) (in + dt F(in))
  bool last;      // the final stage: walls get their held values back

  PSPH_HD void operator()(uint32_t i) const {
    using V = Vec<Real, D>;
    const int n = sp.n;
    const uint32_t ti = p.tag[i];
    Real c[kMaxSpecies], rate[kMaxSpecies];
    PSPH_UNROLL
    for (int k = 0; k < kMaxSpecies; ++k) {
      c[k] = k < n ? in[k][i] : Real(0);
      rate[k] = Real(0);
    }
    if (Tag::is_fluid(ti) && p.key[i] != p.grid.lost_key()) {
      const uint32_t ph_i = Tag::phase(ti);
      const V ri = p.rel(i);
      for_each_neighbour_within(p.grid, p.cell_begin, p.key[i], p.xr, ri, s.kernel.support2, i,
                                [&](uint32_t j, const V&, Real r2, Real rho_j) {
                                  const uint32_t tj = read_only(p.tag + j);
                                  const bool wall = !Tag::is_fluid(tj);
                                  const uint32_t fixed = wall ? sp.wall_fixed[Tag::group(tj)] : ~0u;
                                  if (!fixed) return;  // zero flux through this wall
                                  const Real g = diffusion_pair_geometry(
                                      read_only(p.mass + j) / rho_j, laplacian_weight(s.kernel.f(r2), r2, s.inv_eta2));
                                  const uint32_t ph_j = Tag::phase(tj);
                                  PSPH_UNROLL
                                  for (int k = 0; k < kMaxSpecies; ++k) {
                                    if (k >= n || !((fixed >> k) & 1u)) continue;
                                    const Real d_i = sp.D[k][ph_i];
                                    // a fixed-value wall takes the fluid's diffusivity
                                    const Real d_ij = pair_diffusivity(sp.average, d_i, wall ? d_i : sp.D[k][ph_j]);
                                    rate[k] += diffusion_pair(d_ij, g, c[k], read_only(in[k] + j));
                                  }
                                });
      const Real vol_ratio = p.mass[i] / (p.rho(i) * reference_volume(p, s, i, ti));  // V_i / V0_i
      PSPH_UNROLL
      for (int k = 0; k < kMaxSpecies; ++k) rate[k] *= vol_ratio;
      for (int r = 0; r < sp.n_reactions; ++r)
        add_reaction(sp.reaction[r].k, sp.reaction[r].reactants, sp.reaction[r].products, c, rate);
    }
    const Real fresh = Real(1) - keep;
    const uint32_t held = Tag::is_wall(ti) && last ? sp.wall_fixed[Tag::group(ti)] : 0u;
    PSPH_UNROLL
    for (int k = 0; k < kMaxSpecies; ++k) {
      if (k >= n) continue;
      out[k][i] =
          (held >> k) & 1u ? sp.wall_value[Tag::group(ti)][k] : keep * out[k][i] + fresh * (c[k] + dt * rate[k]);
    }
  }
};

// Ghost values of the held species on wall particles, from the fluid state c (read) into c (walls only).
template <int D, class Real>
struct SpeciesWallGhost {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  SpeciesParams<Real> sp;
  Real* c[kMaxSpecies];

  PSPH_HD void operator()(uint32_t i) const {
    using V = Vec<Real, D>;
    const uint32_t ti = p.tag[i];
    if (Tag::is_fluid(ti) || p.key[i] == p.grid.lost_key()) return;
    const uint32_t held = sp.wall_fixed[Tag::group(ti)];
    if (!held) return;
    Real sum_w = Real(0), sum_cw[kMaxSpecies];
    PSPH_UNROLL
    for (int k = 0; k < kMaxSpecies; ++k) sum_cw[k] = Real(0);
    const V ri = p.rel(i);
    for_each_neighbour_within(
        p.grid, p.cell_begin, p.key[i], p.xr, ri, s.kernel.support2, i,
        [&](uint32_t j, const V&, Real r2, Real) {
          const Real w = s.kernel.w(r2);
          sum_w += w;
          PSPH_UNROLL
          for (int k = 0; k < kMaxSpecies; ++k)
            if ((held >> k) & 1u) sum_cw[k] += w * c[k][j];
        },
        Candidates::fluid_only);
    PSPH_UNROLL
    for (int k = 0; k < kMaxSpecies; ++k) {
      if (!((held >> k) & 1u)) continue;
      const Real c_w = sp.wall_value[Tag::group(ti)][k];
      c[k][i] = sum_w > Real(0) ? Real(2) * c_w - sum_cw[k] / sum_w : c_w;
    }
  }
};

// After the species step: the mass and density of miscible fluid particles follow their concentrations
// (physics/miscibility.hpp). The mass is V0 rho0(C) from the stored V0, so that its rounding does not
// accumulate step after step (which, in float, drifts the total mass by ~1e-5 in 10^4 steps).
template <int D, class Real>
struct MiscibleUpdate {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  SpeciesParams<Real> sp;
  Real* c[kMaxSpecies];  // the species arrays
  Lanes4<Real>* prev;    // Verlet's second level, density in lane 3 (null with the symplectic integrator)

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t ti = p.tag[i];
    if (!Tag::is_fluid(ti)) return;
    Real ci[kMaxSpecies];
    PSPH_UNROLL
    for (int k = 0; k < kMaxSpecies; ++k) ci[k] = k < sp.n ? c[k][i] : Real(0);
    const Real mass = p.ref_volume[i] * mixed_reference_density(sp.miscible, s.phase[Tag::phase(ti)].eos.rho0, ci);
    const Real ratio = mass / p.mass[i];
    p.mass[i] = mass;
    // the volume m/rho, hence rho/rho0 and the pressure, are kept (up to rounding: the pressure is set anew)
    set_fluid_density(p, s, i, ti, p.rho(i) * ratio);
    if (prev) prev[i].c[3] *= ratio;
  }
};

// Per-particle contributions to the species totals sum_i V0_i C_s,i over fluid particles.
template <int D, class Real>
struct SpeciesTotalsFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  int n;
  Real* c[kMaxSpecies];

  PSPH_HD SpeciesTotals operator()(uint32_t i) const {
    SpeciesTotals t;
    const uint32_t ti = p.tag[i];
    if (!Tag::is_fluid(ti)) return t;
    const double v0 = static_cast<double>(reference_volume(p, s, i, ti));
    for (int k = 0; k < n; ++k) t.amount[k] = v0 * static_cast<double>(c[k][i]);
    return t;
  }
};

}  // namespace porosph
