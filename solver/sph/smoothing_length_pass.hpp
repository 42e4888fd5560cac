#pragma once
// Adaptive smoothing length (physics/smoothing_length.hpp), recomputed at the start of every step:
//   PilotDensityPass   each fluid particle's pilot estimate with the fixed h0, stored as its log in hsml
//   LogPilotFunctor    the reduction to log g = (1/N) sum log pilot over the fluid
//   SmoothingLengthUpdate   h_i = lambda_i h0 from the pilot and g
// Walls keep h0: their spacing never changes, and a wall deep in a thick wall sees a truncated support
// that would otherwise inflate its h.
#include "neighbours/neighbour_loop.hpp"
#include "physics/smoothing_length.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

struct LogSum {
  double sum = 0;
  uint64_t count = 0;
  PSPH_HD static LogSum combine(const LogSum& a, const LogSum& b) { return LogSum{a.sum + b.sum, a.count + b.count}; }
};
struct CombineLogSum {
  PSPH_HD LogSum operator()(const LogSum& a, const LogSum& b) const { return LogSum::combine(a, b); }
};

template <int D, class Real>
struct PilotDensityPass {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  // m_j / rho0_j (number-density pilot) or m_j (mass-density pilot)
  PSPH_HD Real weight(uint32_t j, uint32_t tj) const {
    const Real m = read_only(p.mass + j);
    return s.mp.vh_mass_pilot ? m : m * s.phase[Tag::phase(tj)].eos.inv_rho0;
  }

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t ti = p.tag[i];
    if (!Tag::is_fluid(ti)) {
      p.hsml[i] = s.h;
      return;
    }
    if (p.key[i] == p.grid.lost_key()) return;
    using V = Vec<Real, D>;
    const V ri = p.rel(i);
    Real pilot = weight(i, ti) * s.kernel.w(Real(0));
    for_each_neighbour_within(
        p.grid, p.cell_begin, p.key[i], p.xr, ri, s.kernel.support2, i,
        [&](uint32_t j, const V&, Real r2, Real) { pilot += weight(j, read_only(p.tag + j)) * s.kernel.w(r2); });
    p.hsml[i] = log_of(pilot);
  }
};

template <int D, class Real>
struct LogPilotFunctor {
  ParticleView<D, Real> p;
  PSPH_HD LogSum operator()(uint32_t i) const {
    if (!Tag::is_fluid(p.tag[i]) || p.key[i] == p.grid.lost_key()) return LogSum{};
    return LogSum{static_cast<double>(p.hsml[i]), 1};
  }
};

template <int D, class Real>
struct SmoothingLengthUpdate {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  Real log_mean;

  PSPH_HD void operator()(uint32_t i) const {
    if (!Tag::is_fluid(p.tag[i])) return;
    const MultiphaseParams<D, Real>& m = s.mp;
    p.hsml[i] = adaptive_smoothing_length(s.h, m.vh_k, m.vh_eps, p.hsml[i], log_mean, m.vh_lambda_min, m.vh_lambda_max);
  }
};

}  // namespace porosph
