#pragma once
// A fluid particle's pressure lives in lane 3 of its velocity slot and always equals its EOS pressure: every
// pass that changes a fluid density (the density updates of both integrators, the miscible update) writes
// it at once, and the stepper refreshes it after an upload, a restore or new parameters. The wall pass
// (wall_pass.hpp) and the momentum sweeps then read p_j with the velocity they load anyway, instead of
// evaluating the EOS of every fluid neighbour once per pair.
#include "physics/eos.hpp"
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

// Fluid density i set to rho, and its pressure with it.
template <int D, class Real>
PSPH_HD void set_fluid_density(const ParticleView<D, Real>& p, const SphParams<D, Real>& s, uint32_t i, uint32_t tag,
                               Real rho) {
  p.set_rho(i, rho);
  p.set_pressure(i, fluid_pressure(p, s, i, tag, rho));
}

// Every fluid particle's pressure from its density (walls keep theirs, from the wall pass).
template <int D, class Real>
struct FluidPressureFunctor {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD void operator()(uint32_t i) const {
    const uint32_t t = p.tag[i];
    if (Tag::is_fluid(t)) p.set_pressure(i, fluid_pressure(p, s, i, t, p.rho(i)));
  }
};

}  // namespace porosph
