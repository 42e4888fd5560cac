#pragma once
// Time-step limits for weakly compressible SPH (Monaghan 1992; Morris et al. 1997):
//   dt_cfl   = C_cfl h / (c_max + |v|_max)
//   dt_force = C_force sqrt(h / |a|_max)
//   dt_visc  = C_visc h^2 / nu_max
#include <algorithm>
#include <cmath>
#include <limits>

namespace porosph {

struct TimestepLimits {
  double cfl = 0.25, force = 0.25, viscous = 0.125;
};

inline double stable_timestep(const TimestepLimits& c, double h, double c_max, double v_max, double a_max,
                              double nu_max) {
  double dt = c.cfl * h / (c_max + v_max);
  if (a_max > 0) dt = std::min(dt, c.force * std::sqrt(h / a_max));
  if (nu_max > 0) dt = std::min(dt, c.viscous * h * h / nu_max);
  return dt;
}

}  // namespace porosph
