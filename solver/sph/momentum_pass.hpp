#pragma once
// Momentum pass: dv/dt of every fluid particle from one sweep over its neighbours: pressure, laminar
// and artificial viscosity, body force (PHYSICS.md §2, §3), and the XSPH correction. Which terms enter
// is set in SphParams; each term's formula lives in physics/.
#include "neighbours/neighbour_loop.hpp"
#include "physics/xsph.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct MomentumFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD void operator()(uint32_t i) const {
    using V = Vec<Real, D>;
    using PV = ParticleView<D, Real>;
    const uint32_t ti = p.tag[i];
    if (!Tag::is_fluid(ti) || p.key[i] == p.grid.total_cells) return;
    const PhaseParams<Real>& ph_i = s.phase[Tag::phase(ti)];
    const V ri = PV::load(p.rel, i);
    const V vi = PV::load(p.vel, i);
    const Real rho_i = p.rho[i];
    const Real p_i = ph_i.eos.pressure(rho_i);
    const Real c_i = ph_i.eos.c0;
    const Real mu_i = rho_i * ph_i.nu;

    V acc = V::zero();
    V xs = V::zero();
    for_each_neighbour(p.grid, p.cell_start, p.cell_end, p.key[i], [&](uint32_t j, const V& shift) {
      if (j == i) return;
      const V rij = ri - PV::load(p.rel, j) + shift;
      const Real r2 = norm2(rij);
      if (r2 >= s.kernel.support2) return;
      const uint32_t tj = p.tag[j];
      const bool j_fluid = Tag::is_fluid(tj);
      const PhaseParams<Real>& ph_j = s.phase[Tag::phase(tj)];
      const Real f = s.kernel.f(r2);
      const Real rho_j = p.rho[j];
      const Real m_j = p.mass[j];
      const V vij = vi - PV::load(p.vel, j);  // a wall carries its ghost velocity here

      Real coef = pressure_pair(s.pressure_form, m_j, p_i, ph_j.eos.pressure(rho_j), rho_i, rho_j);
      if (s.artificial)
        coef += artificial_viscosity_pair(s.artificial_alpha, s.h, m_j, c_i, ph_j.eos.c0, rho_i, rho_j,
                                          dot(vij, rij), r2, s.eta2);
      acc += rij * (coef * f);
      if (s.laminar) {
        const Real mu_j = rho_j * (j_fluid ? ph_j.nu : ph_i.nu);
        acc += vij * laminar_viscosity_pair(m_j, mu_i, mu_j, rho_i, rho_j, r2 * f, r2, s.eta2);
      }
      if (s.xsph && j_fluid) xs -= vij * xsph_pair(s.xsph_eps, m_j, rho_i, rho_j, s.kernel.w(r2));
    });
    acc += s.gravity;
    PV::store(p.acc, i, acc);
    if (s.xsph) PV::store(p.xsph, i, xs);
  }
};

}  // namespace porosph
