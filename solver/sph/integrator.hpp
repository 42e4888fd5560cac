#pragma once
// Time integration. The default is a symplectic split step with two neighbour sweeps on the same
// neighbour lists:
//   rho^{n+1} = rho^n + dt drho/dt(r^n, v^n)            continuity pass, then DensityUpdate
//   walls from (rho^{n+1}, v^n)                          wall pass (Adami)
//   v^{n+1}   = v^n + dt dv/dt(r^n, v^n, rho^{n+1})     momentum pass, then Advance
//   r^{n+1}   = r^n + dt (v^{n+1} + XSPH + shifting)     Advance; walls move with their group velocity
// Density and velocity, which carry the sound waves, are updated one after the other (a symplectic
// Euler pairing, stable for c dt / h below ~1); evaluating both from one state, as a single-sweep
// kick-drift-kick does, amplifies sound waves every step.
//
// The alternative (integrator = "verlet", as DualSPHysics' default) needs one fused sweep per step:
//   v^{n+1} = v^{n-1} + 2 dt a^n,  rho^{n+1} = rho^{n-1} + 2 dt drho^n,  r^{n+1} = r^n + dt v^n + dt^2/2 a^n
// with a plain Euler step every verlet_reset steps to tie the two leapfrog levels together
// (Verlet 1967; Monaghan 1989). It is stable for c dt / h below about 0.5 and dissipates a little.
#include "sph/fluid_pressure.hpp"
#include "sph/particle_view.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

// The velocity a fluid particle is moved with: its own, plus the XSPH correction and the shifting
// displacement per unit time (physics/shifting.hpp) when they are on.
template <int D, class Real>
PSPH_HD Real transport_velocity(const ParticleView<D, Real>& p, const SphParams<D, Real>& s, uint32_t i, int d,
                                Real v) {
  if (s.xsph) v += p.xsph[d][i];
  if (s.mp.shifting) v += p.shift[d][i];
  return v;
}

template <int D, class Real>
struct DensityUpdateFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  Real dt;

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t t = p.tag[i];
    if (Tag::is_fluid(t)) set_fluid_density(p, s, i, t, p.rho(i) + dt * p.drho(i));
  }
};

template <int D, class Real>
struct AdvanceFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  double dt;

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t t = p.tag[i];
    if (Tag::is_fluid(t)) {
      const Vec<Real, D> a = p.acc(i);
      Vec<Real, D> v = p.vel(i);
      for (int d = 0; d < D; ++d) {
        v[d] += static_cast<Real>(dt) * a[d];
        p.displace(i, d, dt * static_cast<double>(transport_velocity(p, s, i, d, v[d])));
      }
      p.set_vel(i, v);
    } else {
      const auto& g = s.group[Tag::group(t)];
      for (int d = 0; d < D; ++d) p.displace(i, d, dt * static_cast<double>(g.velocity[d]));
    }
  }
};

template <int D, class Real>
struct VerletUpdateFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;
  Lanes4<Real>* prev;  // v^{n-1} and, in lane 3, rho^{n-1}
  double dt;
  bool euler;

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t t = p.tag[i];
    if (Tag::is_fluid(t)) {
      const Real dtr = static_cast<Real>(dt);
      const Lanes4<Real> ad = p.ad[i], old = prev[i];
      const Vec<Real, D> v = p.vel(i);
      Vec<Real, D> v_new;
      for (int d = 0; d < D; ++d) {
        const Real a = ad.c[d];
        const Real dr = static_cast<Real>(dt) * transport_velocity(p, s, i, d, v[d]) + Real(0.5) * dtr * dtr * a;
        p.displace(i, d, static_cast<double>(dr));
        v_new[d] = euler ? v[d] + dtr * a : old.c[d] + Real(2) * dtr * a;
      }
      const Real r = p.rho(i);
      const Real r_new = euler ? r + dtr * ad.c[3] : old.c[3] + Real(2) * dtr * ad.c[3];
      p.set_rho(i, r_new);
      p.vp[i] = Lanes4<Real>::template make<D>(v_new, fluid_pressure(p, s, i, t, r_new));  // one store
      prev[i] = Lanes4<Real>::template make<D>(v, r);
    } else {
      const auto& g = s.group[Tag::group(t)];
      for (int d = 0; d < D; ++d) p.displace(i, d, dt * static_cast<double>(g.velocity[d]));
    }
  }
};

}  // namespace porosph
