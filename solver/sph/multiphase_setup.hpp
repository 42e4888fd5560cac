#pragma once
// The multiphase options of a case in plain doubles (PHYSICS.md §3, §5): pairwise forces, particle
// shifting, adaptive smoothing length, the interface viscosity, a driving pressure gradient and a
// hydrostatic start. Part of PhysicsSetup; make_multiphase_params turns it into what the functors carry.
#include "core/particle_tag.hpp"

namespace porosph {

enum class ViscosityMean : int {
  arithmetic = 0,  // Morris et al. 1997: mu_i + mu_j
  harmonic = 1,    // 4 mu_i mu_j / (mu_i + mu_j): the series conductance of two layers (Cleary & Monaghan 1999)
};

enum class PilotDensity : int {
  number = 0,  // n~ = sum_b (m_b/rho0_b) W(h0): follows the particle spacing, not the phase's density
  mass = 1,    // rho~ = sum_b m_b W(h0): Sigalotti et al. 2006 read literally
};

// Tartakovsky-Meakin strengths s_ij, symmetric over fluid phases and (fluid phase, wall group).
struct PairwiseSetup {
  bool on = false;
  double fluid[kMaxPhases][kMaxPhases] = {};
  double wall[kMaxPhases][kMaxGroups] = {};
};

struct ShiftingSetup {
  double coefficient = 0;        // A of dr = -A h |u| dt grad C (Skillen et al. 2013); 0: off
  double surface_threshold = 0;  // div r below which a particle is at a free surface; 0: 0.75 x dimension
  bool free_surface = true;      // tangential shifting only at free surfaces (Lind et al. 2012)
  bool interface = true;         // no shifting along the normal of a fluid-fluid interface
};

struct VariableHSetup {
  bool on = false;
  double k = 1, eps = 0.5;                     // Sigalotti et al. 2006
  double lambda_min = 0.75, lambda_max = 1.5;  // h / h0 is clamped to this range; 2 lambda_max h0 sizes the cells
  PilotDensity pilot = PilotDensity::number;
};

struct MultiphaseSetup {
  PairwiseSetup pairwise;
  ShiftingSetup shifting;
  VariableHSetup variable_h;
  ViscosityMean viscosity_mean = ViscosityMean::arithmetic;
  double pressure_gradient[3] = {0, 0, 0};  // imposed mean grad p: every fluid particle gets -grad p / rho
  bool hydrostatic_start = false;           // initial densities from the hydrostatic pressure of the columns
};

}  // namespace porosph
