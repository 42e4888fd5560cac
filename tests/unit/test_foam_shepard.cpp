// Shepard-normalised Wendland interpolation (foamTools/src/shepard.hpp) against analytic fields sampled
// on a particle lattice, with the errors the kernel predicts:
//  - full support: a linear field comes back to round-off level on a regular lattice (the kernel-weighted
//    centroid of a symmetric neighbourhood is the point itself; off-lattice points leave a residue far
//    below 1e-3 |grad f| dp), a quadratic one with the bias 1/2 H : M2 of the kernel's second moment,
//    M2 = 5/18 h^2 per axis in 2D (4/15 h^2 in 3D), to within 2 %;
//  - truncated support (near the edge of the particles): a convex combination of values within 2h, so
//    the error is at most 2h |grad f|;
//  - periodic boxes: minimum images give edge points the interior accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "shepard.hpp"

using namespace porosph::foam;

namespace {

struct Lattice {
  std::vector<Vec3> pts;
  std::vector<double> vol;
};

// Points (i + 1/2) dp inside [0, n dp]^dim, the way PoroSPH lays its particles.
Lattice lattice(int n, double dp, int dim) {
  Lattice l;
  const int nz = dim == 3 ? n : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        l.pts.push_back({(i + 0.5) * dp, (j + 0.5) * dp, dim == 3 ? (k + 0.5) * dp : 0.0});
        l.vol.push_back(std::pow(dp, dim));
      }
  return l;
}

std::vector<Vec3> random_points(int count, double lo, double hi, int dim, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) out.push_back({u(gen), u(gen), dim == 3 ? u(gen) : 0.05});
  return out;
}

template <class F>
std::vector<double> sample(const std::vector<Vec3>& pts, F f) {
  std::vector<double> v;
  for (const auto& p : pts) v.push_back(f(p));
  return v;
}

ShepardSettings settings(int dim, double h) {
  ShepardSettings s;
  s.dim = dim;
  s.h = h;
  return s;
}

constexpr double kDp = 0.02;
constexpr double kH = 2 * kDp;

}  // namespace

TEST(Shepard, LinearFieldIsReproducedWithFullSupport) {
  const Lattice l = lattice(50, kDp, 2);
  const auto targets = random_points(400, 2 * kH, 1 - 2 * kH, 2, 1);
  auto f = [](const Vec3& p) { return 3 + 2 * p[0] - 5 * p[1]; };
  const ShepardInterpolator s(l.pts, l.vol, targets, settings(2, kH));
  const auto got = s.apply(sample(l.pts, f), 1);
  const double grad = std::sqrt(2 * 2 + 5 * 5);
  double worst = 0;
  for (size_t t = 0; t < targets.size(); ++t) worst = std::max(worst, std::fabs(got[t] - f(targets[t])));
  std::printf("linear field, full support: worst error %.3g |grad f| dp\n", worst / (grad * kDp));
  EXPECT_LT(worst, 1e-3 * grad * kDp) << "worst " << worst;
  EXPECT_EQ(s.fallback_count(), 0u);
  for (const double sup : s.support()) EXPECT_NEAR(sup, 1.0, 0.01);
}

TEST(Shepard, QuadraticFieldHasTheKernelSecondMomentBias) {
  const Lattice l = lattice(50, kDp, 2);
  const auto targets = random_points(400, 2 * kH, 1 - 2 * kH, 2, 2);
  auto f = [](const Vec3& p) { return p[0] * p[0] + 2 * p[1] * p[1] - p[0] * p[1]; };
  const ShepardInterpolator s(l.pts, l.vol, targets, settings(2, kH));
  const auto got = s.apply(sample(l.pts, f), 1);
  // 1/2 H : M2 with H = [[2, -1], [-1, 4]] and M2 = 5/18 h^2 I (the off-diagonal moment vanishes)
  const double bias = 0.5 * (2 + 4) * 5.0 / 18.0 * kH * kH;
  double lo = 1e300, hi = -1e300;
  for (size_t t = 0; t < targets.size(); ++t) {
    lo = std::min(lo, (got[t] - f(targets[t])) / bias);
    hi = std::max(hi, (got[t] - f(targets[t])) / bias);
    EXPECT_NEAR(got[t] - f(targets[t]), bias, 0.02 * bias) << t;
  }
  std::printf("quadratic field, full support: error / predicted bias in [%.4f, %.4f]\n", lo, hi);
}

TEST(Shepard, TruncatedSupportStaysWithinTwoHTimesTheGradient) {
  const Lattice l = lattice(50, kDp, 2);
  // points on and just outside the edges of the particle region [0, 1]^2, where the kernel is cut
  std::vector<Vec3> targets;
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    targets.push_back({u, 0.0, 0});
    targets.push_back({0.0, u, 0});
    targets.push_back({1.0 + 0.5 * kDp, u, 0});
    targets.push_back({u, 1.0 - 0.5 * kDp, 0});
  }
  auto f = [](const Vec3& p) { return 1 + 2 * p[0] - 5 * p[1]; };
  ShepardSettings st = settings(2, kH);
  st.min_support = 0;  // no fallback: check the plain Shepard sum
  const ShepardInterpolator s(l.pts, l.vol, targets, st);
  const auto got = s.apply(sample(l.pts, f), 1);
  const double bound = 2 * kH * std::sqrt(2 * 2 + 5 * 5);
  double worst = 0;
  for (size_t t = 0; t < targets.size(); ++t) worst = std::max(worst, std::fabs(got[t] - f(targets[t])));
  std::printf("linear field, cut support: worst error %.3f of the bound 2h |grad f|\n", worst / bound);
  EXPECT_LT(worst, bound);
  EXPECT_GT(worst, 0.05 * bound) << "the cut kernel should show its one-sided bias";
}

TEST(Shepard, PeriodicBoxesGiveEdgePointsFullSupport) {
  const double L = 1.0;
  const Lattice l = lattice(50, kDp, 2);
  auto f = [&](const Vec3& p) { return std::sin(2 * M_PI * p[0] / L); };
  std::vector<Vec3> targets;
  for (int i = 0; i <= 20; ++i) targets.push_back({i * 0.01, 0.5, 0});                  // near x = 0
  for (int i = 0; i <= 20; ++i) targets.push_back({L - i * 0.01, 0.5 + 0.003 * i, 0});  // near x = L
  ShepardSettings st = settings(2, kH);
  st.periodic[0] = st.periodic[1] = true;
  st.box_max[0] = st.box_max[1] = L;
  const ShepardInterpolator s(l.pts, l.vol, targets, st);
  const auto got = s.apply(sample(l.pts, f), 1);
  // interior accuracy: the second-moment bias of a sine, 1/2 f'' M2 = -1/2 (2 pi / L)^2 M2 f
  const double k2m2 = 0.5 * std::pow(2 * M_PI / L, 2) * 5.0 / 18.0 * kH * kH;
  for (size_t t = 0; t < targets.size(); ++t) {
    EXPECT_NEAR(got[t], f(targets[t]) * (1 - k2m2), 0.02 * k2m2 + 1e-6) << targets[t][0];
    EXPECT_NEAR(s.support()[t], 1.0, 0.01);
  }
  // without the wrap, the same points see half a kernel and a one-sided average
  const ShepardInterpolator cut(l.pts, l.vol, targets, settings(2, kH));
  const auto bad = cut.apply(sample(l.pts, f), 1);
  EXPECT_GT(std::fabs(bad[0] - f(targets[0])), 10 * k2m2);
}

TEST(Shepard, PointsWithoutSupportTakeTheFallback) {
  const Lattice l = lattice(10, kDp, 2);
  const std::vector<Vec3> targets{{0.1, 0.1, 0}, {0.5, 0.095, 0}, {-0.3, -0.3, 0}};
  auto f = [](const Vec3& p) { return p[0] + 10 * p[1]; };
  const auto values = sample(l.pts, f);
  ShepardSettings st = settings(2, kH);
  const ShepardInterpolator nearest(l.pts, l.vol, targets, st);
  EXPECT_EQ(nearest.fallback_count(), 2u);
  const auto a = nearest.apply(values, 1);
  EXPECT_NEAR(a[0], f(targets[0]), 1e-12);
  EXPECT_EQ(a[1], values[4 * 10 + 9]);  // the particle at (0.19, 0.09), nearest (0.5, 0.095)
  EXPECT_EQ(a[2], values[0]);
  EXPECT_EQ(nearest.support()[2], 0.0);

  st.fallback = ShepardSettings::Fallback::zero;
  const auto z = ShepardInterpolator(l.pts, l.vol, targets, st).apply(values, 1);
  EXPECT_EQ(z[1], 0.0);
  EXPECT_EQ(z[2], 0.0);
}

TEST(Shepard, ThreeDimensionalFields) {
  const double dp = 0.05, h = 2 * dp;
  const Lattice l = lattice(20, dp, 3);
  const auto targets = random_points(100, 2 * h, 1 - 2 * h, 3, 4);
  auto lin = [](const Vec3& p) { return 1 - p[0] + 2 * p[1] + 3 * p[2]; };
  auto quad = [](const Vec3& p) { return p[0] * p[0] + p[1] * p[1] + p[2] * p[2]; };
  const ShepardInterpolator s(l.pts, l.vol, targets, settings(3, h));
  std::vector<double> both;
  for (const auto& p : l.pts) both.push_back(lin(p)), both.push_back(quad(p));
  const auto got = s.apply(both, 2);
  const double bias = 0.5 * 6 * 4.0 / 15.0 * h * h;
  for (size_t t = 0; t < targets.size(); ++t) {
    EXPECT_NEAR(got[2 * t], lin(targets[t]), 1e-3 * std::sqrt(14.0) * dp);
    EXPECT_NEAR(got[2 * t + 1] - quad(targets[t]), bias, 0.02 * bias);
  }
}
