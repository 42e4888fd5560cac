#pragma once
// Everything a pair or particle functor needs besides particle data, as one plain struct that is passed
// by value to CPU loops and GPU kernels alike.
#include "core/particle_tag.hpp"
#include "neighbours/cell_grid.hpp"
#include "physics/continuity.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/eos.hpp"
#include "physics/kernel.hpp"
#include "physics/momentum.hpp"
#include "sph/multiphase_params.hpp"

namespace porosph {

template <class Real>
struct PhaseParams {
  TaitEos<Real> eos;
  Real nu;  // kinematic viscosity
};

template <int D, class Real>
struct WallGroupParams {
  Vec<Real, D> velocity;      // prescribed
  Vec<Real, D> acceleration;  // prescribed (enters the Adami wall pressure)
};

template <int D, class Real>
struct SphParams {
  Wendland<D, Real> kernel;
  Real h, eta2, inv_eta2;
  Real search2;  // squared neighbour search radius: kernel.support2, or (2 h_max)^2 with variable h
  int n_phases;
  PhaseParams<Real> phase[kMaxPhases];
  int n_groups;
  WallGroupParams<D, Real> group[kMaxGroups];
  bool moving_walls;  // some group's prescribed velocity is not zero
  Vec<Real, D> gravity;

  PressureForm pressure_form;
  ContinuityForm continuity_form;
  bool laminar;
  bool artificial;
  Real artificial_alpha;
  bool xsph;
  Real xsph_eps;
  DensityDiffusion density_diffusion;
  Real delta_h_c0;  // delta * h * c0 of density diffusion
  // Fourtakas' hydrostatic density gradient rho0 g / c0^2 of each phase (physics/density_diffusion.hpp),
  // zero along periodic directions, whose density has no hydrostatic profile
  Vec<Real, D> hydrostatic_gradient[kMaxPhases];

  MultiphaseParams<D, Real> mp;
};

}  // namespace porosph
