#pragma once
// Tait equation of state (PHYSICS.md §2, §3): P = B [ (rho/rho0)^gamma - 1 ], B = c0^2 rho0 / gamma,
// one per phase. gamma = 7 and gamma = 1 take exact multiplication paths instead of pow.
#include "core/hd.hpp"

namespace porosph {

template <class Real>
struct TaitEos {
  Real rho0, inv_rho0, B, gamma, inv_gamma, c0;
  Real background;  // background pressure added to every particle (0 unless the case asks)

  static TaitEos make(double rho0_, double c0_, double gamma_, double B_override, double background_) {
    TaitEos e;
    e.rho0 = static_cast<Real>(rho0_);
    e.inv_rho0 = static_cast<Real>(1.0 / rho0_);
    e.gamma = static_cast<Real>(gamma_);
    e.inv_gamma = static_cast<Real>(1.0 / gamma_);
    e.B = static_cast<Real>(B_override > 0 ? B_override : c0_ * c0_ * rho0_ / gamma_);
    // with a shared B the sound speed follows from it: c0 = sqrt(gamma B / rho0)
    e.c0 = static_cast<Real>(std::sqrt(gamma_ * static_cast<double>(e.B) / rho0_));
    e.background = static_cast<Real>(background_);
    return e;
  }

  PSPH_HD Real ratio_pow_gamma(Real x) const {
    if (gamma == Real(7)) {
      const Real x2 = x * x;
      return x2 * x2 * x2 * x;
    }
    if (gamma == Real(1)) return x;
    return pow_of(x, gamma);
  }
  PSPH_HD Real pressure(Real rho) const { return B * (ratio_pow_gamma(rho * inv_rho0) - Real(1)) + background; }
  // The same about a particle's own reference density (miscible fluids, physics/miscibility.hpp).
  PSPH_HD Real pressure(Real rho, Real rho0_particle) const {
    return B * (ratio_pow_gamma(rho / rho0_particle) - Real(1)) + background;
  }

  // Inverse of pressure(); pressures below the EOS floor (-B) are clamped just above it.
  PSPH_HD Real density(Real p) const {
    Real x = (p - background) / B + Real(1);
    x = max_of(x, Real(1e-3));
    if (gamma == Real(1)) return rho0 * x;
    return rho0 * pow_of(x, inv_gamma);
  }
};

}  // namespace porosph
