#pragma once
// MultiphaseSetup -> MultiphaseParams (host only).
#include "sph/multiphase_params.hpp"
#include "sph/physics_setup.hpp"

namespace porosph {

template <int D, class Real>
MultiphaseParams<D, Real> make_multiphase_params(const PhysicsSetup& s) {
  const MultiphaseSetup& m = s.mp;
  MultiphaseParams<D, Real> p{};
  p.pairwise = m.pairwise.on;
  for (int a = 0; a < kMaxPhases; ++a) {
    for (int b = 0; b < kMaxPhases; ++b) p.s_fluid[a][b] = static_cast<Real>(m.pairwise.fluid[a][b]);
    for (int g = 0; g < kMaxGroups; ++g) p.s_wall[a][g] = static_cast<Real>(m.pairwise.wall[a][g]);
  }
  p.harmonic_viscosity = m.viscosity_mean == ViscosityMean::harmonic;
  p.driving = false;
  for (int d = 0; d < D; ++d) {
    p.pressure_gradient[d] = static_cast<Real>(m.pressure_gradient[d]);
    p.driving = p.driving || m.pressure_gradient[d] != 0;
  }
  p.shifting = m.shifting.coefficient > 0;
  p.shift_a = static_cast<Real>(m.shifting.coefficient);
  p.shift_surface_threshold =
      static_cast<Real>(m.shifting.surface_threshold > 0 ? m.shifting.surface_threshold : 0.75 * s.dim);
  p.shift_free_surface = m.shifting.free_surface;
  p.shift_interface = m.shifting.interface;
  p.variable_h = m.variable_h.on;
  p.vh_k = static_cast<Real>(m.variable_h.k);
  p.vh_eps = static_cast<Real>(m.variable_h.eps);
  p.vh_lambda_min = static_cast<Real>(m.variable_h.lambda_min);
  p.vh_lambda_max = static_cast<Real>(m.variable_h.lambda_max);
  p.vh_mass_pilot = m.variable_h.pilot == PilotDensity::mass;
  p.multiphase_walls = s.phases.size() > 1;
  return p;
}

}  // namespace porosph
