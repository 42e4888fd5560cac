#pragma once
// What the functors need of the multiphase options (sph/multiphase_setup.hpp), in working precision.
// Part of SphParams, so it travels by value as a kernel parameter: the strength tables are
// 8 x 8 + 8 x 16 numbers.
#include "core/particle_tag.hpp"
#include "core/vec.hpp"

namespace porosph {

template <int D, class Real>
struct MultiphaseParams {
  bool pairwise;
  Real s_fluid[kMaxPhases][kMaxPhases];  // s_ij between fluid phases
  Real s_wall[kMaxPhases][kMaxGroups];   // s_ij between a fluid phase and a wall group

  bool harmonic_viscosity;  // ViscosityMean::harmonic

  bool driving;
  Vec<Real, D> pressure_gradient;

  bool shifting;
  Real shift_a;  // A (the displacement is -A h |u| dt grad C)
  Real shift_surface_threshold;
  bool shift_free_surface, shift_interface;

  bool variable_h;
  Real vh_k, vh_eps, vh_lambda_min, vh_lambda_max;
  bool vh_mass_pilot;  // PilotDensity::mass

  bool multiphase_walls;  // more than one phase: a wall acts as the phase of the fluid particle it faces
};

}  // namespace porosph
