#pragma once
// Surface tension and contact angle of the Tartakovsky-Meakin pairwise force (physics/pairwise_force.hpp),
// so that a case can give sigma and a contact angle instead of strengths (host only).
//
// Theory (mechanical route, sharp interface, uniform number density n = dp^-D, range R = 2h): the force
// F = s cos(1.5 pi r/R) derives from the potential phi(r) = -s (1 + sin(1.5 pi r/R)) / (1.5 pi/R), and
// cutting a bulk of pair potential s phi1 along a plane costs (Dupre) 2 gamma = -n^2 int_{y<0<y'} s phi1.
// With phases a, b of equal spacing this gives
//   sigma_ab = K (s_aa + s_bb - 2 s_ab) / 2,   K = c_D n^2 R^(D+2),
//   c_2 = (2/k) int_0^1 x^2 (1 + sin kx) dx = 0.0951356,  c_3 = (pi/k) int_0^1 x^3 (1 + sin kx) dx = 0.0847148,
// k = 1.5 pi (unit test Calibration.ContinuumCoefficients integrates them). A phase against vacuum is
// the case s_bb = s_ab = 0. The particle lattice and the kernel-smoothed interface change K: the
// factor C_D(h/dp) = K_measured / K_theory comes from the Young-Laplace drops of
// tutorials/pairwise-calibration (data in its laplace_*.csv, fit in calibration.json).
//
// Contact angle (Young, cos theta = (sigma_nb - sigma_wb) / sigma_wn, the wall a phase of the same
// spacing): cos theta = (s_nn - s_ww + 2 (s_wb - s_nb)) / (s_ww + s_nn - 2 s_wn); the wall's own s_bb
// cancels. Measured sessile drops (same tutorial) map the desired angle to the Young angle to request.
#include <cmath>

namespace porosph {

struct PairwiseCalibration {
  static constexpr double c2 = 0.0951356263, c3 = 0.0847147857;

  // Measured C_D at h/dp = 1.5, 2.0, 2.5 (linear interpolation, constant beyond the ends): 2D drops of
  // 8, 10 and 12.5 dp fitted through the origin (tutorials/pairwise-calibration/README.md); the held-out
  // 16 dp drop's jump is predicted within -3.3 %, -0.7 % and +4.6 %.
  static constexpr double h_over_dp[3] = {1.5, 2.0, 2.5};
  static constexpr double factor2[3] = {0.9921, 0.9885, 0.9272};
  // 3D at h/dp = 1.5: drops of 8, 10 and 12.5 dp (R^2 0.994), the held-out 16 dp drop within -4.7 %;
  // h/dp = 2 and 2.5 are not measured in 3D and keep the theory's 1.
  static constexpr double factor3[3] = {0.9915, 1.0, 1.0};
  // Sessile drops: cos theta_measured = a + b cos theta_Young (least squares over 45-135 degrees, 2D,
  // h = 2.5 dp; largest error of the fit 2.3 degrees).
  static constexpr double angle_a = 0.0759, angle_b = 0.9226;

  static double factor(int dim, double h_over_dp_) {
    const double* f = dim == 2 ? factor2 : factor3;
    if (h_over_dp_ <= h_over_dp[0]) return f[0];
    for (int k = 0; k < 2; ++k)
      if (h_over_dp_ <= h_over_dp[k + 1]) {
        const double t = (h_over_dp_ - h_over_dp[k]) / (h_over_dp[k + 1] - h_over_dp[k]);
        return f[k] + t * (f[k + 1] - f[k]);
      }
    return f[2];
  }

  // K of the continuum theory (no measured factor).
  static double theory(int dim, double dp, double h) {
    const double R = 2 * h, x = R / dp;
    return dim == 2 ? c2 * x * x * x * x : c3 * x * x * x * x * x / dp;
  }

  // Bulk virial pressure of a phase of like strength s: P = -v_D n^2 R^(D+1) s (negative: cohesion),
  // v_2 = (pi/2) int_0^1 x^2 cos(kx) dx, v_3 = (2 pi/3) int_0^1 x^3 cos(kx) dx in magnitude. A background
  // pressure of at least 2 |P| keeps the total pressure positive; below that, pairwise-bonded particles
  // clump and the continuity density drifts up. Returns |P|.
  static constexpr double v2 = 0.3033122419, v3 = 0.2988773848;
  static double virial_pressure(int dim, double dp, double h, double s) {
    const double x = 2 * h / dp;  // n^2 R^(D+1) = x^(D+1) / dp^(D-1)
    return (dim == 2 ? v2 * x * x * x / dp : v3 * x * x * x * x / (dp * dp)) * s;
  }

  // sigma = K (s_aa + s_bb - 2 s_ab) / 2 with the measured factor.
  static double K(int dim, double dp, double h) { return factor(dim, h / dp) * theory(dim, dp, h); }

  // The Young-law angle to ask for so that the measured angle is theta (radians in and out).
  static double young_angle(double theta) {
    double c = (std::cos(theta) - angle_a) / angle_b;
    c = c < -1 ? -1 : (c > 1 ? 1 : c);
    return std::acos(c);
  }

  // s_wb giving contact angle theta of fluid w against fluid n (s_nn = s_wn = s_nb = 0: vacuum).
  static double wall_strength(double theta, double s_ww, double s_nn, double s_wn, double s_nb) {
    const double c = std::cos(young_angle(theta));
    return s_nb + 0.5 * (c * (s_ww + s_nn - 2 * s_wn) - (s_nn - s_ww));
  }
};

}  // namespace porosph
