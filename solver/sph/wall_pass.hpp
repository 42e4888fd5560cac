#pragma once
// Wall pass: every wall particle gathers its fluid neighbours and gets the Adami pressure (and, through
// its EOS, a density) and the no-slip ghost velocity. Runs before the momentum sweep. The fluid's
// pressures are already in their velocity slots (fluid_pressure.hpp), which no thread writes here.
#include "neighbours/batched_neighbour_loop.hpp"
#include "physics/wall_adami.hpp"
#include "sph/fluid_pressure.hpp"
#include "sph/pair_kernel.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct WallPassFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD_SWEEP void operator()(uint32_t i) const {
    const uint32_t ti = p.tag[i];
    if (Tag::is_fluid(ti) || p.key[i] == p.grid.lost_key()) return;
    using V = Vec<Real, D>;
    const V ri = p.rel(i);
    AdamiWallSums<Real, D> sums;
    const Real h_i = s.mp.variable_h ? p.hsml[i] : s.h;
    const auto visit = [&](uint32_t j, const V& rij, Real r2, Real rho_j) {
      const Real w = pair_kernel(s, s.mp.variable_h, h_i, p.hsml, j, r2).w.w(r2);
      const auto& vp_j = read_only(p.vp + j);
      sums.add(w, vp_j.c[3], vp_j.template head<D>(), rho_j, rij);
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
