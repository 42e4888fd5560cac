#pragma once
// The pair terms a fluid sweep is compiled for. In a sweep built for a fixed set the case's term switches
// are constants, so its pair loop carries no branch, parameter load or reciprocal for a term the case
// does not use (on the 3D dam break a fifth of a pair's instructions on sm_90, bench/README.md), as
// DualSPHysics does with a template per switch combination. A case that matches no fixed set runs the
// sweep that reads its switches from SphParams; the sums are the same either way.
#include <type_traits>

#include "sph/sph_params.hpp"

namespace porosph {

enum class TermSet : int {
  any,                     // every switch from the case, the multiphase terms included
  no_multiphase,           // no multiphase term (adaptive h, walls of several phases, harmonic viscosity, pairwise
                           // forces, shifting); the other switches from the case
  free_surface,            // one phase, no multiphase term, Monaghan pressure, standard continuity, artificial
                           // viscosity and Molteni density diffusion; no laminar viscosity, no XSPH, walls at
                           // rest (dam breaks)
  free_surface_fourtakas,  // the same with Fourtakas' density diffusion
  viscous,                 // one phase, no multiphase term, Monaghan pressure, standard continuity, laminar
                           // viscosity; no artificial viscosity, no density diffusion, no XSPH, walls at rest
                           // (pore flow)
  multiphase,              // phases of any density and viscosity (drainage, layers, bubbles, two-phase dam
                           // breaks): the multiphase terms from the case but an adaptive h, Colagrossi's
                           // pressure and continuity forms, laminar viscosity, artificial viscosity from the
                           // case; no density diffusion, no XSPH, walls at rest
};

// The switches of the terms that every case may have (the multiphase ones aside), and whether a wall
// moves (its prescribed velocity enters the continuity equation).
struct FlowSwitches {
  bool laminar, artificial, xsph;
  DensityDiffusion density_diffusion;
  PressureForm pressure;
  ContinuityForm continuity;
  bool moving_walls;
  bool operator==(const FlowSwitches&) const = default;
};

// A case's flow switches, from its SphParams.
template <int D, class Real>
PSPH_HD FlowSwitches flow_switches(const SphParams<D, Real>& s) {
  return {s.laminar, s.artificial, s.xsph, s.density_diffusion, s.pressure_form, s.continuity_form, s.moving_walls};
}

// What a sweep built for a set knows of the case's switches.
struct TermSwitches {
  bool multiphase;            // a multiphase term may be on (then read from SphParams::mp)
  bool variable_h;            // with them, an adaptive smoothing length
  bool fixed;                 // flow is the case's (else read from SphParams by flow_switches)
  bool artificial_from_case;  // in a fixed flow, the artificial viscosity's switch is read all the same
  bool one_phase;             // one phase, one mass, walls sorted after the fluid: no tag or mass read per neighbour
  FlowSwitches flow;
};

PSPH_HD constexpr TermSwitches switches_of(TermSet t) {
  constexpr PressureForm mon = PressureForm::symmetric, col = PressureForm::colagrossi;
  constexpr ContinuityForm std_c = ContinuityForm::standard, col_c = ContinuityForm::colagrossi;
  constexpr DensityDiffusion none = DensityDiffusion::none;
  switch (t) {
    case TermSet::free_surface:
      return {false, false, true, false, true, {false, true, false, DensityDiffusion::molteni, mon, std_c, false}};
    case TermSet::free_surface_fourtakas:
      return {false, false, true, false, true, {false, true, false, DensityDiffusion::fourtakas, mon, std_c, false}};
    case TermSet::viscous:
      return {false, false, true, false, true, {true, false, false, none, mon, std_c, false}};
    case TermSet::multiphase:
      return {true, false, true, true, false, {true, false, false, none, col, col_c, false}};
    case TermSet::no_multiphase:
      return {false, false, false, false, false, {false, false, false, none, mon, std_c, false}};
    case TermSet::any:
      break;
  }
  return {true, true, false, false, false, {false, false, false, none, mon, std_c, false}};
}

// Whether a case needs the multiphase terms of the fluid sweeps.
template <int D, class Real>
bool has_multiphase_terms(const SphParams<D, Real>& s) {
  const auto& m = s.mp;
  return m.variable_h || m.multiphase_walls || m.harmonic_viscosity || m.pairwise || m.shifting;
}

// Whether a case's switches are those of the fixed set t. A set of one phase also assumes that every
// particle has the same mass, which stays (ParticleView::mass0; one_mass: the stepper's particles do).
template <int D, class Real>
bool takes_set(const SphParams<D, Real>& s, TermSet t, bool one_mass) {
  const TermSwitches ts = switches_of(t);
  FlowSwitches flow = flow_switches(s);
  if (ts.artificial_from_case) flow.artificial = ts.flow.artificial;
  return ts.fixed && flow == ts.flow && (ts.multiphase || !has_multiphase_terms(s)) &&
         (ts.variable_h || !s.mp.variable_h) && (!ts.one_phase || (s.n_phases == 1 && one_mass));
}

// The set a case's sweeps run with: the fixed set its switches match (fixed false: none), else the most
// general one it needs.
template <int D, class Real>
TermSet term_set_of(const SphParams<D, Real>& s, bool fixed = true, bool one_mass = true) {
  if (fixed)
    for (const TermSet t :
         {TermSet::free_surface, TermSet::free_surface_fourtakas, TermSet::viscous, TermSet::multiphase})
      if (takes_set(s, t, one_mass)) return t;
  return has_multiphase_terms(s) ? TermSet::any : TermSet::no_multiphase;
}

// Calls f(TermSetConstant<t>{}): the run-time set as a compile-time one.
template <TermSet T>
using TermSetConstant = std::integral_constant<TermSet, T>;

template <class F>
void with_term_set(TermSet t, F&& f) {
  switch (t) {
    case TermSet::no_multiphase:
      return f(TermSetConstant<TermSet::no_multiphase>{});
    case TermSet::free_surface:
      return f(TermSetConstant<TermSet::free_surface>{});
    case TermSet::free_surface_fourtakas:
      return f(TermSetConstant<TermSet::free_surface_fourtakas>{});
    case TermSet::viscous:
      return f(TermSetConstant<TermSet::viscous>{});
    case TermSet::multiphase:
      return f(TermSetConstant<TermSet::multiphase>{});
    case TermSet::any:
      break;
  }
  f(TermSetConstant<TermSet::any>{});
}

}  // namespace porosph
