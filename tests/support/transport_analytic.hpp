#pragma once
// Analytic references of the species equation used by validation tests (PHYSICS.md §4, V4, V5; the
// python versions for the tutorials are in tutorials/common/transport_refs.py).
#include <cmath>
#include <vector>

namespace porosph::test {

// V4: slab C0 in z1 < z < z2, summed over the periodic images of a domain of length L.
inline double slab_c(double z, double t, double D, double z1, double z2, double L, double C0 = 1.0) {
  const double s = std::sqrt(4 * D * t);
  double c = 0;
  for (int k = -3; k <= 3; ++k) c += 0.5 * C0 * (std::erf((z - z1 - k * L) / s) - std::erf((z - z2 - k * L) / s));
  return c;
}

// V5: members of the chain 1 -> 2 -> ... (Bateman 1910) from C0 of member 1; distinct lambdas.
inline std::vector<double> bateman_c(double t, const std::vector<double>& lambda, double C0 = 1.0) {
  std::vector<double> out;
  for (size_t n = 0; n < lambda.size(); ++n) {
    double coef = C0;
    for (size_t i = 0; i < n; ++i) coef *= lambda[i];
    double sum = 0;
    for (size_t i = 0; i <= n; ++i) {
      double den = 1;
      for (size_t j = 0; j <= n; ++j)
        if (j != i) den *= lambda[j] - lambda[i];
      sum += std::exp(-lambda[i] * t) / den;
    }
    out.push_back(coef * sum);
  }
  return out;
}

// Two semi-infinite media, D1 for x < 0 (C0 at t = 0) and D2 for x > 0 (0), continuous C and D dC/dx
// (Crank, The Mathematics of Diffusion, §7.3).
inline double two_media_c(double x, double t, double D1, double D2, double C0 = 1.0) {
  const double A = std::sqrt(D2) / (std::sqrt(D1) + std::sqrt(D2));
  if (x < 0) return C0 * (1 - A * std::erfc(-x / (2 * std::sqrt(D1 * t))));
  return C0 * (1 - A) * std::erfc(x / (2 * std::sqrt(D2 * t)));
}

}  // namespace porosph::test
