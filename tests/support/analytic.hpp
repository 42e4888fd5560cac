#pragma once
// Analytic references used by validation tests (PHYSICS.md §6).
#include <cmath>

namespace porosph::test {

// V1: Morris et al. 1997 start-up Poiseuille flow, body force F, plates at y = 0 and L.
inline double poiseuille_u(double y, double t, double F, double nu, double L, int terms = 400) {
  double u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < terms; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(M_PI * y * k / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

// V2: start-up Couette flow, upper plate at V0.
inline double couette_u(double y, double t, double V0, double nu, double L, int terms = 400) {
  double u = V0 * y / L;
  for (int n = 1; n <= terms; ++n)
    u += 2 * V0 / (n * M_PI) * (n % 2 ? -1.0 : 1.0) * std::sin(n * M_PI * y / L) *
         std::exp(-nu * n * n * M_PI * M_PI * t / (L * L));
  return u;
}

// V3: steady two-layer channel flow (Bird, Stewart & Lightfoot 2006, example 2.5-1): plates at y = 0 and
// L, fluid I (mu1) below y = L/2, fluid II (mu2) above, driven by G = -dp/dx.
inline double two_layer_u(double y, double G, double mu1, double mu2, double L) {
  const double b = L / 2, x = (y - b) / b, s = mu1 + mu2;
  const double mu = x < 0 ? mu1 : mu2;
  return G * b * b / (2 * mu) * (2 * mu / s + (mu1 - mu2) / s * x - x * x);
}

}  // namespace porosph::test
