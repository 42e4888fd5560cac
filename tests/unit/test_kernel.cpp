// Wendland C2 kernel: normalisation, gradient, compact support (PHYSICS.md §1).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/kernel.hpp"

using namespace porosph;

namespace {

// Integral of W over the plane (2D) or space (3D) by composite Simpson in r.
template <int D>
double kernel_integral(double h) {
  const auto k = Wendland<D, double>::make(h);
  const int n = 20000;
  const double R = 2 * h, dr = R / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double shell = D == 2 ? 2 * M_PI * r : 4 * M_PI * r * r;
    const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += wgt * k.w(r * r) * shell;
  }
  return s * dr / 3;
}

}  // namespace

TEST(Kernel, IntegratesToOne2D) {
  for (double h : {1e-5, 0.013, 2.0}) EXPECT_NEAR(kernel_integral<2>(h), 1.0, 1e-10) << "h = " << h;
}

TEST(Kernel, IntegratesToOne3D) {
  for (double h : {1e-5, 0.013, 2.0}) EXPECT_NEAR(kernel_integral<3>(h), 1.0, 1e-10) << "h = " << h;
}

TEST(Kernel, PeakValueMatchesAlpha) {
  const double h = 0.5;
  EXPECT_DOUBLE_EQ((Wendland<2, double>::make(h).w(0)), 7.0 / (4 * M_PI * h * h));
  EXPECT_DOUBLE_EQ((Wendland<3, double>::make(h).w(0)), 21.0 / (16 * M_PI * h * h * h));
}

template <int D>
void check_gradient() {
  const double h = 0.7;
  const auto k = Wendland<D, double>::make(h);
  for (double q = 0.05; q < 2.0; q += 0.0731) {
    const double r = q * h, e = 1e-6 * h;
    const double dwdr = (k.w((r + e) * (r + e)) - k.w((r - e) * (r - e))) / (2 * e);
    // grad W = f r_vec, so dW/dr = f r
    EXPECT_NEAR(k.f(r * r) * r, dwdr, 1e-7 * std::abs(k.w(0) / h)) << "q = " << q;
    double w, f;
    k.w_and_f(r * r, w, f);
    EXPECT_DOUBLE_EQ(w, k.w(r * r));
    EXPECT_DOUBLE_EQ(f, k.f(r * r));
  }
}

TEST(Kernel, GradientMatchesFiniteDifferences2D) { check_gradient<2>(); }
TEST(Kernel, GradientMatchesFiniteDifferences3D) { check_gradient<3>(); }

TEST(Kernel, CompactSupport) {
  const double h = 1.3;
  const auto k2 = Wendland<2, double>::make(h);
  const auto k3 = Wendland<3, double>::make(h);
  for (double q : {2.0, 2.0 + 1e-12, 2.5, 10.0}) {
    const double r2 = q * h * q * h;
    EXPECT_EQ(k2.w(r2), 0.0);
    EXPECT_EQ(k2.f(r2), 0.0);
    EXPECT_EQ(k3.w(r2), 0.0);
    EXPECT_EQ(k3.f(r2), 0.0);
  }
  for (double q : {0.0, 0.5, 1.0, 1.9, 1.999}) {
    EXPECT_GT(k2.w(q * h * q * h), 0.0);
    EXPECT_GT(k3.w(q * h * q * h), 0.0);
  }
  // W and its gradient vanish continuously at the edge (C2 kernel)
  const double edge = 2 * h * (1 - 1e-4);
  EXPECT_LT(k2.w(edge * edge), 1e-12 * k2.w(0) * 1e4);
}
