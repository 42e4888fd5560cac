// The SPH pair operators of physics/ on a regular lattice: the viscous term is a Laplacian, the pressure
// pair is antisymmetric (momentum conservation), artificial viscosity only acts on approaching pairs,
// and the Adami wall pressure reproduces a hydrostatic field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/density_diffusion.hpp"
#include "physics/kernel.hpp"
#include "physics/momentum.hpp"
#include "physics/wall_adami.hpp"

using namespace porosph;

namespace {

// Morris viscous term of one particle at the origin of a square lattice, for u_x = y^2 (Laplacian 2),
// with rho = 1, nu = 1, so that the sum equals the discrete Laplacian of u_x.
double lattice_laplacian_of_y2(double h_over_dp) {
  const double dp = 1.0, h = h_over_dp * dp, eta2 = 0.01 * h * h;
  const auto k = Wendland<2, double>::make(h);
  const int n = static_cast<int>(2 * h_over_dp) + 1;
  double lap = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if (!i && !j) continue;
      const double rx = -i * dp, ry = -j * dp;  // r_0j = r_0 - r_j
      const double r2 = rx * rx + ry * ry;
      const double f = k.f(r2);
      if (f == 0) continue;
      const double vij = 0.0 - (j * dp) * (j * dp);
      lap += laminar_viscosity_pair(dp * dp, 1.0, 1.0, 1.0, 1.0, laplacian_weight(f, r2, 1.0 / eta2)) * vij;
    }
  return lap;
}

}  // namespace

TEST(Operators, ViscousTermIsALaplacianOnALattice) {
  // h = 2 dp is the default: the lattice sum is within 0.5 % of the exact Laplacian.
  EXPECT_NEAR(lattice_laplacian_of_y2(2.0), 2.0, 0.01);
  EXPECT_NEAR(lattice_laplacian_of_y2(1.5), 2.0, 0.01);
}

// The weight (r . grad W) / max(r^2, eta^2), f r = grad W: f above eta, f r^2/eta^2 below.
TEST(Operators, RegularisationOnlyActsBelowEta) {
  const double f = -3.0, eta2 = 0.01;
  for (const double r2 : {4.0, 0.0101, 0.0099, 1e-6})
    EXPECT_NEAR(laplacian_weight(f, r2, 1.0 / eta2), r2 * f / std::max(r2, eta2), 1e-15 * std::abs(f)) << r2;
  EXPECT_EQ(laplacian_weight(f, 4.0, 1.0 / eta2), f);
}

TEST(Operators, PressurePairConservesMomentum) {
  // force on i from j is m_i * coef_ij * grad_i W_ij; on j from i it is m_j * coef_ji * grad_j W_ji, and
  // grad_j W_ji = -grad_i W_ij: the sum vanishes when m_i coef_ij = m_j coef_ji.
  for (auto form : {PressureForm::symmetric, PressureForm::colagrossi}) {
    const double mi = 2.0, mj = 3.0, pi = 10, pj = -4, ri = 1000, rj = 998;
    EXPECT_NEAR(mi * pressure_pair(form, mj, pressure_of_i(pi, ri), pj, rj),
                mj * pressure_pair(form, mi, pressure_of_i(pj, rj), pi, ri), 1e-12);
  }
}

TEST(Operators, ArtificialViscosityActsOnApproachOnly) {
  EXPECT_EQ(artificial_viscosity_pair(0.1, 1.0, 1.0, 10.0, 10.0, 1000.0, 1000.0, +0.5, 1.0, 0.01), 0.0);
  // approaching: the coefficient of grad_i W_ij = F r_ij (F < 0) is negative, i.e. the pair is pushed apart
  EXPECT_LT(artificial_viscosity_pair(0.1, 1.0, 1.0, 10.0, 10.0, 1000.0, 1000.0, -0.5, 1.0, 0.01), 0.0);
}

TEST(Operators, ArtificialViscosityIsMonaghans) {
  // -m_j Pi_ij with Pi_ij = -alpha cbar mu_ij / rhobar, mu_ij = h v.r / (r^2 + eta^2), written out with
  // unequal sound speeds and densities (the pair function folds the two divisions into one).
  const double alpha = 0.1, h = 0.02, mj = 3.5e-3, ci = 12.0, cj = 9.0, ri = 1003.0, rj = 996.5;
  const double v_dot_r = -2.5e-4, r2 = 6.4e-4, eta2 = 0.01 * h * h;
  const double mu = h * v_dot_r / (r2 + eta2);
  const double pi_ij = -alpha * 0.5 * (ci + cj) * mu / (0.5 * (ri + rj));
  EXPECT_NEAR(artificial_viscosity_pair(alpha, h, mj, ci, cj, ri, rj, v_dot_r, r2, eta2), -mj * pi_ij,
              1e-14 * mj * std::abs(pi_ij));
}

TEST(Operators, DensityDiffusionIsALaplacian) {
  // Molteni-Colagrossi term with delta h c0 = 1 on rho = y^2 around a lattice point: Laplacian 2.
  const double dp = 1.0, h = 2.0, eta2 = 0.01 * h * h;
  const auto k = Wendland<2, double>::make(h);
  double s = 0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      if (!i && !j) continue;
      const double rx = -i, ry = -j, r2 = rx * rx + ry * ry, f = k.f(r2);
      const double rho_j = 1.0 + j * j * dp * dp;  // rho = 1 + y^2
      s += density_diffusion_pair(1.0, dp * dp * rho_j, rho_j, density_difference(1.0, rho_j),
                                  laplacian_weight(f, r2, 1.0 / eta2));
    }
  EXPECT_NEAR(s, 2.0, 0.01);
}

// Fourtakas et al. 2019 on a hydrostatic density field rho = rho0 + grad_H . r: below a free surface (the
// lattice cut off above i), where Molteni's term diffuses the gradient, the dynamic difference is zero for
// every pair; in a full neighbourhood a curvature on top of it still diffuses as the Laplacian.
TEST(Operators, FourtakasDiffusionLeavesTheHydrostaticProfile) {
  const double dp = 1.0, h = 2.0, eta2 = 0.01 * h * h, rho0 = 1000;
  const auto k = Wendland<2, double>::make(h);
  const Vec<double, 2> grad_h{{0.0, -rho0 * 9.81 / (10.0 * 10.0)}};  // rho0 g / c0^2, g = -9.81 along y
  const auto rho_at = [&](double x, double y) { return rho0 + grad_h[0] * x + grad_h[1] * y; };
  for (const bool curved : {false, true}) {
    double molteni = 0, fourtakas = 0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        if ((!i && !j) || (!curved && j > 0)) continue;  // flat: i at the free surface
        const Vec<double, 2> r_j{{double(i), double(j)}}, rij{{-r_j[0], -r_j[1]}};
        const double r2 = norm2(rij), f = k.f(r2), wt = laplacian_weight(f, r2, 1.0 / eta2);
        const double rho_j = rho_at(r_j[0], r_j[1]) + (curved ? j * j * dp * dp : 0.0);  // + y^2
        const double rho_i = rho_at(0, 0), m_j = dp * dp * rho_j;
        molteni += density_diffusion_pair(1.0, m_j, rho_j, density_difference(rho_i, rho_j), wt);
        fourtakas += density_diffusion_pair(1.0, m_j, rho_j, dynamic_density_difference(rho_i, rho_j, grad_h, rij), wt);
      }
    if (curved) {
      EXPECT_NEAR(fourtakas, 2.0, 0.01);  // the Laplacian of y^2 alone
    } else {
      EXPECT_NEAR(fourtakas, 0.0, 1e-12);
      // Molteni's: the one-sided sum of the gradient, about |grad_H| / h (0.05 here)
      EXPECT_GT(std::abs(molteni), 0.1 * std::abs(grad_h[1]) / h);
    }
  }
}

TEST(Operators, AdamiWallPressureIsHydrostatic) {
  // Fluid above a wall particle at the origin, p = rho g (H - y), gravity -g along y.
  const double rho = 1000, g = 9.81, H = 1.0, h = 0.02;
  const auto k = Wendland<2, double>::make(h);
  AdamiWallSums<double, 2> sums;
  for (int i = -5; i <= 5; ++i)
    for (int j = 1; j <= 5; ++j) {
      const double x = i * 0.01, y = j * 0.01 - 0.005;
      Vec<double, 2> r_wf{{-x, -y}};
      const double w = k.w(norm2(r_wf));
      if (w == 0) continue;
      sums.add(w, rho * g * (H - y), Vec<double, 2>{{0.1, 0}}, rho, r_wf);
    }
  double p_w;
  Vec<double, 2> ghost;
  ASSERT_TRUE(sums.finish(Vec<double, 2>{{0, -g}}, Vec<double, 2>{{0, 0}}, p_w, ghost));
  EXPECT_NEAR(p_w, rho * g * H, 1e-9 * rho * g * H);  // the field extended to the wall particle
  EXPECT_NEAR(ghost[0], -0.1, 1e-12);                 // no-slip mirror of the fluid velocity
}
