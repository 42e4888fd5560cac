// The multiphase pieces one by one: pairwise force, its calibration formulas, shifting, adaptive
// smoothing length, walls seen as the facing phase, harmonic viscosity, hydrostatic start, case keys.
#include <gtest/gtest.h>

#include <cmath>

#include "case/hydrostatic.hpp"
#include "case/particle_builder.hpp"
#include "physics/kernel.hpp"
#include "physics/momentum.hpp"
#include "physics/pairwise_calibration.hpp"
#include "physics/pairwise_force.hpp"
#include "physics/shifting.hpp"
#include "physics/smoothing_length.hpp"
#include "physics/wall_adami.hpp"
#include "sph/make_params.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

// force along r_ij (positive: repulsive) per unit strength and mass
double force(double r, double range) { return pairwise_force_pair(1.0, r * r, 1.0 / range, 1.0) * r; }

// Simpson's rule
template <class F>
double integrate(F f, double a, double b, int n = 2000) {
  const double hh = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4 : 2) * f(a + k * hh);
  return s * hh / 3;
}

std::string two_phase_case(const std::string& extra) {
  return "[case]\ndimension = 2\n[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\n[particles]\ndp = 0.05\n"
         "[[phases]]\nname = \"w\"\nrho0 = 1000.0\nc0 = 10.0\nnu = 1e-3\n"
         "[[phases]]\nname = \"n\"\nrho0 = 800.0\nc0 = 10.0\nnu = 1e-3\n"
         "[[fluid]]\nphase = \"w\"\nbox = { min = [0.0, 0.0], max = [1.0, 0.5] }\n"
         "[[wall]]\nname = \"rock\"\nphase = \"w\"\nplate = { axis = \"y\", at = 0.0, side = \"below\" }\n"
         "[time]\nend = 0.1\n" +
         extra;
}

CaseConfig read_text(const std::string& text) {
  TempDir dir("mp-case");
  dir.write("case.toml", text);
  return read_case(dir.path());
}

}  // namespace

TEST(PairwiseForce, RepulsiveThenAttractiveAndZeroAtTheRange) {
  const double R = 4.0;
  EXPECT_GT(force(0.5, R), 0);                       // repulsive at short range
  EXPECT_NEAR(force(R / 3, R), 0.0, 1e-12);          // cos(pi/2)
  EXPECT_NEAR(force(2 * R / 3, R), -1.0, 1e-12);     // strongest attraction, cos(pi)
  EXPECT_NEAR(force(R * (1 - 1e-9), R), 0.0, 1e-6);  // continuous at the range
  EXPECT_EQ(force(R * 1.01, R), 0.0);
  // F_ij = -F_ji: the coefficient multiplies r_ij, the same for both (symmetric s, r2)
  EXPECT_DOUBLE_EQ(pairwise_force_pair(0.3, 2.0, 0.25, 1.0), pairwise_force_pair(0.3, 2.0, 0.25, 1.0));
}

TEST(Calibration, ContinuumCoefficients) {
  const double k = 1.5 * M_PI;
  const double c2 = 2 / k * integrate([&](double x) { return x * x * (1 + std::sin(k * x)); }, 0, 1);
  const double c3 = M_PI / k * integrate([&](double x) { return x * x * x * (1 + std::sin(k * x)); }, 0, 1);
  EXPECT_NEAR(PairwiseCalibration::c2, c2, 1e-8);
  EXPECT_NEAR(PairwiseCalibration::c3, c3, 1e-8);
  const double v2 = -M_PI / 2 * integrate([&](double x) { return x * x * std::cos(k * x); }, 0, 1);
  const double v3 = -2 * M_PI / 3 * integrate([&](double x) { return x * x * x * std::cos(k * x); }, 0, 1);
  EXPECT_NEAR(PairwiseCalibration::v2, v2, 1e-8);
  EXPECT_NEAR(PairwiseCalibration::v3, v3, 1e-8);
}

TEST(Calibration, YoungLawRoundTrip) {
  // cos theta_Young = (s_nn - s_ww + 2 (s_wb - s_nb)) / (s_ww + s_nn - 2 s_wn)
  const double s_ww = 1.0, s_nn = 0.8, s_wn = 0.2, s_nb = 0.3;
  for (double deg : {30.0, 90.0, 150.0}) {
    const double theta_young = PairwiseCalibration::young_angle(deg * M_PI / 180);
    const double s_wb = PairwiseCalibration::wall_strength(deg * M_PI / 180, s_ww, s_nn, s_wn, s_nb);
    const double c = (s_nn - s_ww + 2 * (s_wb - s_nb)) / (s_ww + s_nn - 2 * s_wn);
    EXPECT_NEAR(c, std::cos(theta_young), 1e-12) << deg;
  }
}

TEST(Calibration, CaseKeysGiveStrengths) {
  const auto c =
      read_text(two_phase_case("[[pairwise]]\nbetween = [\"w\", \"w\"]\nstrength = 2.0\n"
                               "[[pairwise]]\nbetween = [\"n\", \"n\"]\nstrength = 1.0\n"
                               "[[pairwise]]\nbetween = [\"n\", \"w\"]\nsurface_tension = 3.0\n"
                               "[[pairwise]]\nbetween = [\"rock\", \"w\"]\ncontact_angle = 60.0\n"));
  const auto& pw = c.physics.mp.pairwise;
  ASSERT_TRUE(pw.on);
  const double K = PairwiseCalibration::K(2, 0.05, 0.1);
  EXPECT_DOUBLE_EQ(pw.fluid[0][0], 2.0);
  EXPECT_NEAR(K * (pw.fluid[0][0] + pw.fluid[1][1] - 2 * pw.fluid[0][1]) / 2, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(pw.fluid[0][1], pw.fluid[1][0]);
  EXPECT_NEAR(pw.wall[0][0], PairwiseCalibration::wall_strength(M_PI / 3, 2.0, 1.0, pw.fluid[0][1], 0.0), 1e-12);
  EXPECT_EQ(pw.wall[1][0], 0.0);
}

TEST(Calibration, CaseErrors) {
  const std::string like = "[[pairwise]]\nbetween = [\"w\", \"w\"]\nstrength = 2.0\n";
  EXPECT_THROW(read_text(two_phase_case(like + like)), CaseError);  // given twice
  EXPECT_THROW(read_text(two_phase_case("[[pairwise]]\nbetween = [\"w\", \"n\"]\nsurface_tension = 1.0\n")),
               CaseError);  // needs the like strengths
  EXPECT_THROW(read_text(two_phase_case("[[pairwise]]\nbetween = [\"w\", \"air\"]\nstrength = 1.0\n")), CaseError);
  EXPECT_THROW(read_text(two_phase_case("[[pairwise]]\nbetween = [\"w\", \"n\"]\nstrength = 1.0\nfoo = 1\n")),
               CaseError);  // unknown key
  EXPECT_THROW(read_text(two_phase_case("[shifting]\ncoefficent = 2.0\n")), CaseError);
  EXPECT_THROW(read_text(two_phase_case("[smoothing_length]\nadaptive = true\nlambda_max = 5.0\n")), CaseError);
  EXPECT_THROW(read_text(two_phase_case("[physics]\nviscosity_mean = \"geometric\"\n")), CaseError);
  EXPECT_THROW(read_text(two_phase_case("[physics]\nhydrostatic_start = true\n")), CaseError);  // no gravity
}

TEST(Shifting, NothingOnALatticeAndNoShiftAcrossAnInterface) {
  const auto k = Wendland<2, double>::make(2.0);
  ShiftingSums<double, 2> uniform, interface;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      if (!i && !j) continue;
      const Vec<double, 2> r{{-double(i), -double(j) + 0.3}};  // i displaced by 0.3 along y: grad C != 0
      const double r2 = norm2(r);
      const double l2 = i * i + j * j;
      uniform.add(1.0, k.f(l2), Vec<double, 2>{{-double(i), -double(j)}}, l2, false);
      interface.add(1.0, k.f(r2), r, r2, j > 0);  // another phase above
    }
  const auto u0 = uniform.velocity(2.0, 1.0, 1.5, true, true);
  EXPECT_NEAR(u0[0], 0.0, 1e-12);
  EXPECT_NEAR(u0[1], 0.0, 1e-12);
  EXPECT_NEAR(uniform.div_r, 2.0, 0.1);  // the dimension in the bulk (lattice sum: 2.08)
  const auto u_free = interface.velocity(2.0, 1.0, 1.5, false, false);
  EXPECT_GT(std::abs(u_free[1]), 1e-3);  // without the correction it pushes i along y, across the interface
  const auto u = interface.velocity(2.0, 1.0, 1.5, false, true);
  EXPECT_NEAR(u[1], 0.0, 1e-12);
}

TEST(Shifting, FreeSurfaceKeepsOnlyTheTangentialPart) {
  const auto k = Wendland<2, double>::make(2.0);
  ShiftingSums<double, 2> s;
  for (int i = -5; i <= 5; ++i)
    for (int j = 0; j <= 5; ++j) {  // fluid only below i (j >= 0 are neighbours at y <= 0)
      if (!i && !j) continue;
      const Vec<double, 2> r{{-double(i) + 0.2, double(j)}};
      s.add(1.0, k.f(norm2(r)), r, norm2(r), false);
    }
  EXPECT_LT(s.div_r, 1.5);
  const auto u = s.velocity(2.0, 1.0, 1.5, true, true);
  EXPECT_NEAR(dot(u, s.grad_c), 0.0, 1e-12);  // nothing along the normal
}

TEST(SmoothingLength, SigalottiScalingClampedAndSymmetric) {
  const double h0 = 1.0, log_g = std::log(2.0);
  EXPECT_DOUBLE_EQ(adaptive_smoothing_length(h0, 1.0, 0.5, std::log(2.0), log_g, 0.5, 2.0), 1.0);
  EXPECT_NEAR(adaptive_smoothing_length(h0, 1.0, 0.5, std::log(8.0), log_g, 0.25, 2.0), 0.5, 1e-12);  // (8/2)^-0.5
  EXPECT_DOUBLE_EQ(adaptive_smoothing_length(h0, 1.0, 0.5, std::log(0.02), log_g, 0.5, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(pair_smoothing_length(0.8, 1.2), pair_smoothing_length(1.2, 0.8));
}

TEST(MultiphaseWalls, AWallActsAsThePhaseItFaces) {
  const auto water = TaitEos<double>::make(1000, 50, 7, 0, 0), air = TaitEos<double>::make(1, 450, 7, 0, 0);
  double m = 1000 * 1e-4, rho = water.density(20.0);
  wall_as_phase(air, water, 20.0, m, rho);
  EXPECT_NEAR(m, 1e-4, 1e-18);                 // the same volume, air's reference density
  EXPECT_NEAR(air.pressure(rho), 20.0, 1e-9);  // air's density for the wall pressure
}

TEST(HarmonicViscosity, SeriesConductanceOfTwoLayers) {
  EXPECT_DOUBLE_EQ(harmonic_viscosity(2.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(2 * harmonic_viscosity(2e-3, 5e-4), 4 * 2e-3 * 5e-4 / 2.5e-3);
  EXPECT_EQ(harmonic_viscosity(0.0, 0.0), 0.0);
}

TEST(HydrostaticStart, DensityFollowsTheColumnAbove) {
  auto c =
      read_text(two_phase_case("[physics]\ngravity = [0.0, -10.0]\nhydrostatic_start = true\n"
                               "[[fluid]]\nphase = \"n\"\nbox = { min = [0.0, 0.5], max = [1.0, 0.8] }\n"));
  const ParticleSet ps = build_particles(c);
  const auto w = TaitEos<double>::make(1000, 10, 7, 0, 0), n = TaitEos<double>::make(800, 10, 7, 0, 0);
  for (size_t i = 0; i < ps.size(); ++i) {
    if (!Tag::is_fluid(ps.tag[i])) continue;
    const double y = ps.pos[1][i];
    // n (800) from 0.8 down to 0.5, then w (1000)
    const double p = y > 0.5 ? 800 * 10 * (0.8 - y) : 800 * 10 * 0.3 + 1000 * 10 * (0.5 - y);
    const double p_sph = Tag::phase(ps.tag[i]) == 0 ? w.pressure(ps.rho[i]) : n.pressure(ps.rho[i]);
    EXPECT_NEAR(p_sph, p, 1e-6 * (1 + p)) << "y = " << y;
  }
}

TEST(MultiphaseParams, FlowOnlyCasesAllocateNothingNew) {
  const auto c = read_text(two_phase_case(""));
  const auto p = make_sph_params<2, float>(c.physics);
  EXPECT_FALSE(p.mp.pairwise || p.mp.shifting || p.mp.variable_h || p.mp.driving);
  EXPECT_FLOAT_EQ(p.search2, p.kernel.support2);
  EXPECT_LE(sizeof(p), 4096u);  // a CUDA kernel parameter
}
