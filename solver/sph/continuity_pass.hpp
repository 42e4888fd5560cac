#pragma once
// Continuity pass: drho/dt of every fluid particle from one sweep over its neighbours
// (PHYSICS.md §2, §3), plus density diffusion when it is switched on.
#include "neighbours/neighbour_loop.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct ContinuityFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD void operator()(uint32_t i) const {
    using V = Vec<Real, D>;
    using PV = ParticleView<D, Real>;
    const uint32_t ti = p.tag[i];
    if (!Tag::is_fluid(ti) || p.key[i] == p.grid.total_cells) return;
    const V ri = PV::load(p.rel, i);
    const V vi = PV::load(p.vel, i);
    const Real rho_i = p.rho[i];
    Real drho = Real(0);
    for_each_neighbour(p.grid, p.cell_start, p.cell_end, p.key[i], [&](uint32_t j, const V& shift) {
      if (j == i) return;
      const V rij = ri - PV::load(p.rel, j) + shift;
      const Real r2 = norm2(rij);
      if (r2 >= s.kernel.support2) return;
      const uint32_t tj = p.tag[j];
      const bool j_fluid = Tag::is_fluid(tj);
      const Real f = s.kernel.f(r2);
      const Real m_j = p.mass[j];
      const Real rho_j = p.rho[j];
      // A wall enters with its prescribed velocity: no penetration, whatever its ghost velocity is.
      const V vj = j_fluid ? PV::load(p.vel, j) : s.group[Tag::group(tj)].velocity;
      drho += continuity_pair(s.continuity_form, m_j, rho_i, rho_j) * f * dot(vi - vj, rij);
      if (j_fluid && s.density_diffusion == DensityDiffusion::molteni)
        drho += density_diffusion_pair(s.delta_h_c0, m_j, rho_i, rho_j, r2 * f, r2, s.eta2);
    });
    p.drho[i] = drho;
  }
};

}  // namespace porosph
