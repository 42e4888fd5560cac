#pragma once
// The physical set-up in plain doubles, independent of dimension and precision: what a case file
// describes. make_sph_params / make_grid turn it into what the functors of one backend use.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "physics/continuity.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/momentum.hpp"
#include "physics/timestep.hpp"
#include "sph/multiphase_setup.hpp"
#include "sph/species_setup.hpp"

namespace porosph {

struct PhaseSetup {
  std::string name;
  double rho0 = 1000, c0 = 10, gamma = 7, nu = 0;
};

struct WallGroupSetup {
  std::string name;
  double velocity[3] = {0, 0, 0};
  uint32_t fixed_species = 0;       // bit s: the group holds species s at a value (else zero flux)
  std::vector<double> fixed_value;  // that value per species
};

enum class Integrator {
  symplectic,  // two sweeps per step, density then velocity (default)
  verlet,      // one fused sweep per step, two-level leapfrog with an Euler step every verlet_reset steps
};

struct PhysicsSetup {
  int dim = 2;
  double dp = 0, h = 0;
  double domain_min[3] = {0, 0, 0}, domain_max[3] = {0, 0, 0};
  bool periodic[3] = {false, false, false};

  std::vector<PhaseSetup> phases;
  bool use_shared_B = false;  // one B for all phases (the seed's multiphase choice)
  double background_pressure = 0;
  std::vector<WallGroupSetup> groups;
  double gravity[3] = {0, 0, 0};

  PressureForm pressure_form = PressureForm::symmetric;
  ContinuityForm continuity_form = ContinuityForm::standard;
  bool laminar = true;
  double artificial_alpha = 0;  // 0: off
  double xsph_eps = 0;          // 0: off
  DensityDiffusion density_diffusion = DensityDiffusion::none;
  double delta = 0.1;

  Integrator integrator = Integrator::symplectic;
  int verlet_reset = 40;
  // Neighbour cells widened by skin x support, so that the cell sort is redone only when a particle has
  // drifted more than half the skin out of its cell (CellGrid::skin); 0: re-sorted every step.
  double skin = 0;

  MultiphaseSetup mp;
  TransportSetup transport;  // species, decay chains, reactions, miscibility

  // The neighbour search radius: the kernel support 2h, or 2 h_max with an adaptive smoothing length.
  double support() const { return 2.0 * h_max(); }
  double h_max() const { return mp.variable_h.on ? h * mp.variable_h.lambda_max : h; }
  double h_min() const { return mp.variable_h.on ? h * mp.variable_h.lambda_min : h; }
  double eta2() const { return 0.01 * h * h; }
  // With shared_B every phase gets the largest c0^2 rho0 / gamma; its sound speed follows from it.
  double shared_B() const {
    double B = 0;
    for (const auto& p : phases) B = std::max(B, p.c0 * p.c0 * p.rho0 / p.gamma);
    return B;
  }
  // The largest sound speed sqrt(gamma B / rho0): a miscible species lighter than its phase lowers rho0.
  double max_c0() const {
    double c = 0;
    for (const auto& p : phases) {
      const double B = use_shared_B ? shared_B() : p.c0 * p.c0 * p.rho0 / p.gamma;
      double rho_min = p.rho0;
      for (const auto& s : transport.species)
        if (s.density > 0) rho_min = std::min(rho_min, s.density);
      c = std::max(c, !use_shared_B && rho_min == p.rho0 ? p.c0 : std::sqrt(p.gamma * B / rho_min));
    }
    return c;
  }
  double max_nu() const {
    double m = 0;
    for (const auto& p : phases) m = p.nu > m ? p.nu : m;
    return m;
  }
};

}  // namespace porosph
