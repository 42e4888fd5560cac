#pragma once
// Wall pass: every wall particle gathers its fluid neighbours and gets the Adami pressure (and, through
// its EOS, a density) and the no-slip ghost velocity; every fluid particle gets its EOS pressure, which
// the momentum sweep then reads instead of evaluating the EOS once per pair. Runs before that sweep.
#include "neighbours/neighbour_loop.hpp"
#include "physics/wall_adami.hpp"
#include "sph/pair_kernel.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

// EOS pressure of fluid particle i, about its own reference density m/V0 when miscibility gives it one.
template <int D, class Real>
PSPH_HD Real fluid_pressure(const ParticleView<D, Real>& p, const SphParams<D, Real>& s, uint32_t i, uint32_t tag) {
  const TaitEos<Real>& eos = s.phase[Tag::phase(tag)].eos;
  return p.ref_volume ? eos.pressure(p.rho[i], p.mass[i] / p.ref_volume[i]) : eos.pressure(p.rho[i]);
}

template <int D, class Real>
struct WallPassFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t ti = p.tag[i];
    if (Tag::is_fluid(ti)) {
      p.pressure[i] = fluid_pressure(p, s, i, ti);
      return;
    }
    if (p.key[i] == p.grid.lost_key()) return;
    using V = Vec<Real, D>;
    const V ri = ParticleView<D, Real>::load(p.rel, i);
    AdamiWallSums<Real, D> sums;
    const Real h_i = s.mp.variable_h ? p.hsml[i] : s.h;
    for_each_neighbour_within(
        p.grid, p.cell_start, p.cell_end, p.key[i], p.rel, ri, s.search2, i, [&](uint32_t j, const V& rij, Real r2) {
          const uint32_t tj = p.tag[j];
          if (!Tag::is_fluid(tj)) return;
          const Real w = pair_kernel(s, h_i, p.hsml, j, r2).w.w(r2);
          sums.add(w, fluid_pressure(p, s, j, tj), ParticleView<D, Real>::load(p.vel, j), p.rho[j], rij);
        });
    const auto& g = s.group[Tag::group(ti)];
    Real p_w;
    V v_ghost;
    sums.finish(s.gravity - g.acceleration, g.velocity, p_w, v_ghost);
    p.rho[i] = s.phase[Tag::phase(ti)].eos.density(p_w);
    p.pressure[i] = p_w;
    ParticleView<D, Real>::store(p.vel, i, v_ghost);
  }
};

}  // namespace porosph
