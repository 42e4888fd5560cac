#pragma once
// Wall pass: every wall particle gathers its fluid neighbours and gets the Adami pressure (and, through
// its EOS, a density) and the no-slip ghost velocity; every fluid particle gets its EOS pressure, which
// the momentum sweep then reads instead of evaluating the EOS once per pair. Runs before that sweep.
#include "neighbours/batched_neighbour_loop.hpp"
#include "physics/wall_adami.hpp"
#include "sph/pair_kernel.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

// EOS pressure of fluid particle i of density rho, about its own reference density m/V0 when
// miscibility gives it one.
template <int D, class Real>
PSPH_HD Real fluid_pressure(const ParticleView<D, Real>& p, const SphParams<D, Real>& s, uint32_t i, uint32_t tag,
                            Real rho) {
  const TaitEos<Real>& eos = s.phase[Tag::phase(tag)].eos;
  return p.ref_volume ? eos.pressure(rho, p.mass[i] / p.ref_volume[i]) : eos.pressure(rho);
}

template <int D, class Real>
struct WallPassFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD_SWEEP void operator()(uint32_t i) const {
    const uint32_t ti = p.tag[i];
    if (Tag::is_fluid(ti)) {
      p.set_pressure(i, fluid_pressure(p, s, i, ti, p.rho(i)));
      return;
    }
    if (p.key[i] == p.grid.lost_key()) return;
    using V = Vec<Real, D>;
    const V ri = p.rel(i);
    AdamiWallSums<Real, D> sums;
    const Real h_i = s.mp.variable_h ? p.hsml[i] : s.h;
    const auto visit = [&](uint32_t j, const V& rij, Real r2, Real rho_j) {
      const uint32_t tj = read_only(p.tag + j);
      const Real w = pair_kernel(s, s.mp.variable_h, h_i, p.hsml, j, r2).w.w(r2);
      // j's velocity lanes one by one: its pressure lane is being written by j's own thread
      sums.add(w, fluid_pressure(p, s, j, tj, rho_j), p.vel(j), rho_j, rij);
    };
    // Only fluid neighbours count: the wall block of each cell is skipped whole.
    for_each_sweep_neighbour(p.grid, p.cell_begin, p.key[i], p.xr, ri, s.search2, i, visit, Candidates::fluid_only);
    const auto& g = s.group[Tag::group(ti)];
    Real p_w;
    V v_ghost;
    sums.finish(s.gravity - g.acceleration, g.velocity, p_w, v_ghost);
    p.set_rho(i, s.phase[Tag::phase(ti)].eos.density(p_w));
    p.vp[i] = Lanes4<Real>::template make<D>(v_ghost, p_w);
  }
};

}  // namespace porosph
