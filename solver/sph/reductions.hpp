#pragma once
// Per-particle contributions to StepStats and Totals; the backend reduces them.
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"
#include "sph/step_stats.hpp"

namespace porosph {

template <int D, class Real>
struct StepStatsFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD StepStats operator()(uint32_t i) const {
    StepStats s;
    if (p.key[i] == p.grid.lost_key()) {
      s.lost = 1;
      s.first_bad_id = p.id[i];
    }
    if (!Tag::is_fluid(p.tag[i])) return s;
    double v2 = 0, a2 = 0;
    bool finite = true;
    const Lanes4<Real> xr = p.xr[i], vp = p.vp[i], ad = p.ad[i];
    for (int d = 0; d < D; ++d) {
      const double v = vp.c[d], a = ad.c[d], x = p.grid.cell_relative ? xr.c[d] : p.pos[d][i];
      v2 += v * v;
      a2 += a * a;
      finite = finite && (x - x == 0.0);
    }
    const double r = xr.c[3];
    finite = finite && (v2 - v2 == 0.0) && (a2 - a2 == 0.0) && (r - r == 0.0);
    if (!finite) {
      s.non_finite = 1;
      if (p.id[i] < s.first_bad_id) s.first_bad_id = p.id[i];
      return s;
    }
    s.v_max2 = v2;
    s.a_max2 = a2;
    // Against the particle's own reference density: m / V0 where a species is miscible (rho0(C)).
    const double inv_rho0 = p.ref_volume ? static_cast<double>(p.ref_volume[i]) / static_cast<double>(p.mass[i])
                                         : static_cast<double>(this->s.phase[Tag::phase(p.tag[i])].eos.inv_rho0);
    s.rho_min = s.rho_max = r * inv_rho0;
    s.rho_min_id = s.rho_max_id = p.id[i];
    return s;
  }
};

template <int D, class Real>
struct TotalsFunctor {
  ParticleView<D, Real> p;

  PSPH_HD Totals operator()(uint32_t i) const {
    Totals t;
    const uint32_t tag = p.tag[i];
    if (!Tag::is_fluid(tag)) return t;
    const double m = p.mass[i];
    double v2 = 0;
    const Lanes4<Real> vp = p.vp[i];
    for (int d = 0; d < D; ++d) {
      const double v = vp.c[d];
      v2 += v * v;
      t.momentum[d] = m * v;
    }
    t.kinetic = 0.5 * m * v2;
    t.mass[Tag::phase(tag)] = m;
    return t;
  }
};

}  // namespace porosph
