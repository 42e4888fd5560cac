// Tait equation of state (PHYSICS.md §2, §3).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/eos.hpp"
#include "sph/make_params.hpp"

using namespace porosph;

TEST(Eos, ZeroPressureAtReferenceDensity) {
  const auto e = TaitEos<double>::make(1000, 10, 7, 0, 0);
  EXPECT_DOUBLE_EQ(e.pressure(1000), 0.0);
  EXPECT_DOUBLE_EQ(e.B, 10.0 * 10.0 * 1000 / 7);
  const auto bg = TaitEos<double>::make(1000, 10, 7, 0, 123.0);
  EXPECT_DOUBLE_EQ(bg.pressure(1000), 123.0);
}

TEST(Eos, FastPathsEqualPow) {
  for (double gamma : {7.0, 1.0, 1.4, 3.0}) {
    const auto e = TaitEos<double>::make(800, 3, gamma, 0, 0);
    for (double rho : {760.0, 799.0, 800.0, 812.0, 900.0}) {
      const double ref = e.B * (std::pow(rho / 800.0, gamma) - 1);
      EXPECT_NEAR(e.pressure(rho), ref, 1e-12 * e.B) << "gamma " << gamma << " rho " << rho;
    }
  }
}

TEST(Eos, DensityInvertsPressure) {
  for (double gamma : {7.0, 1.0, 1.4}) {
    const auto e = TaitEos<double>::make(1000, 20, gamma, 0, 5.0);
    for (double rho : {950.0, 1000.0, 1003.0, 1100.0}) EXPECT_NEAR(e.density(e.pressure(rho)), rho, 1e-9);
  }
}

TEST(Eos, SharedBGivesOneStiffnessForAllPhases) {
  PhysicsSetup s;
  s.dim = 2;
  s.h = 1;
  s.dp = 1;
  s.phases = {{"water", 1000, 50, 7, 1e-6}, {"air", 1, 450, 1.4, 1e-5}};
  s.use_shared_B = true;
  const auto p = make_sph_params<2, double>(s);
  EXPECT_DOUBLE_EQ(p.phase[0].eos.B, p.phase[1].eos.B);
  EXPECT_DOUBLE_EQ(p.phase[0].eos.B, std::max(50.0 * 50 * 1000 / 7, 450.0 * 450 * 1 / 1.4));
  // sound speed follows from the shared B
  EXPECT_NEAR(p.phase[1].eos.c0, std::sqrt(1.4 * p.phase[1].eos.B / 1.0), 1e-9);
  EXPECT_NEAR(s.max_c0(), p.phase[1].eos.c0, 1e-9);
}
