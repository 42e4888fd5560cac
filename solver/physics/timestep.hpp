#pragma once
// Time-step limits for weakly compressible SPH (Monaghan 1992; Morris et al. 1997) and for the species
// equation (PHYSICS.md §4):
//   dt_cfl       = C_cfl h / (c_max + |v|_max)
//   dt_force     = C_force sqrt(h / |a|_max)
//   dt_visc      = C_visc h^2 / nu_max
//   dt_diffusion = C_diff h^2 / D_max       explicit diffusion: the two-stage species update is stable for
//                                           dt lambda_max <= 2, and the SPH Laplacian's largest eigenvalue
//                                           (the checkerboard mode) is 6.3-7.0 D/h^2 on 2D and 3D lattices
//                                           at h = 1.3-3 dp (Wendland), at most 14 D/h^2 for any particle
//                                           arrangement: C_diff = 0.1 is stable even then
//   dt_reaction  = C_react / k_max          k_max: the largest first-order rate (decay lambda, k, or k C of
//                                           the partner of a bimolecular reaction); its error is (k dt)^2 / 6
//                                           per unit of k t
#include <algorithm>
#include <cmath>
#include <limits>

namespace porosph {

struct TimestepLimits {
  double cfl = 0.25, force = 0.25, viscous = 0.125, diffusion = 0.1, reaction = 0.01;
};

inline double stable_timestep(const TimestepLimits& c, double h, double c_max, double v_max, double a_max,
                              double nu_max, double D_max = 0, double rate_max = 0) {
  double dt = c.cfl * h / (c_max + v_max);
  if (a_max > 0) dt = std::min(dt, c.force * std::sqrt(h / a_max));
  if (nu_max > 0) dt = std::min(dt, c.viscous * h * h / nu_max);
  if (D_max > 0) dt = std::min(dt, c.diffusion * h * h / D_max);
  if (rate_max > 0) dt = std::min(dt, c.reaction / rate_max);
  return dt;
}

}  // namespace porosph
