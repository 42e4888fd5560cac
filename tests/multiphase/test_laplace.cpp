// Young-Laplace with the Tartakovsky-Meakin pairwise force (2D): static drops of phase a in phase b
// (equal densities, s_aa = s_bb = 0.05, s_ab = 0.01, h = 2 dp) of radii 8, 10 and 12.5 dp. The pressure
// jump must be linear in 1/R (R^2 >= 0.99), its slope within 5 % of the calibrated sigma
// (physics/pairwise_calibration.hpp), and that sigma must predict the jump of a 16 dp drop within 5 %.
#include <cmath>
#include <cstdio>

#include "multiphase/multiphase_support.hpp"
#include "physics/pairwise_calibration.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

constexpr double kDp = 0.01, kH = 0.02, kLike = 0.05, kUnlike = 0.01;

// The drop case of tutorials/pairwise-calibration/drops.py: periodic box 2R + 16 dp, no gravity,
// background pressure 2 |P_virial| (docs/physics.md).
std::string drop_case(double radius, double end) {
  const double L = std::ceil((2 * radius + 16 * kDp) / kDp - 1e-9) * kDp;
  const double bg = 2 * PairwiseCalibration::virial_pressure(2, kDp, kH, kLike);
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "[case]\ndimension = 2\n[domain]\nmin = [0.0, 0.0]\nmax = [%.10g, %.10g]\nperiodic = [\"x\", \"y\"]\n"
                "[particles]\ndp = %g\nh_over_dp = 2.0\n"
                "[[phases]]\nname = \"a\"\nrho0 = 1000.0\nc0 = 2.5\nnu = 0.01\n"
                "[[phases]]\nname = \"b\"\nrho0 = 1000.0\nc0 = 2.5\nnu = 0.01\n"
                "[physics]\npressure_form = \"colagrossi\"\ncontinuity_form = \"colagrossi\"\n"
                "background_pressure = %.10g\n"
                "[[pairwise]]\nbetween = [\"a\", \"a\"]\nstrength = %g\n"
                "[[pairwise]]\nbetween = [\"b\", \"b\"]\nstrength = %g\n"
                "[[pairwise]]\nbetween = [\"a\", \"b\"]\nstrength = %g\n"
                "[[fluid]]\nphase = \"b\"\nbox = { min = [0.0, 0.0], max = [%.10g, %.10g] }\n"
                "[[fluid]]\nphase = \"a\"\nsphere = { centre = [%.10g, %.10g], radius = %g }\n"
                "[time]\nend = %g\noutput_interval = %g\nhistory_every = 1000\n",
                L, L, kDp, bg, kLike, kLike, kUnlike, L, L, L / 2, L / 2, radius, end, end / 20);
  return buf;
}

struct Jump {
  double radius, dp;
};

// Mean pressure inside (r < R - 2h) minus outside (r > R + 2h) over the frames at t >= t_from, R from
// the drop's area.
Jump measure(const std::filesystem::path& out, double t_from) {
  double sum = 0, radius = 0;
  int n = 0;
  for (const auto& f : read_series(out)) {
    if (f.time < t_from) continue;
    const auto a = phase_particles(f, 0);
    const auto x = f.coord(0), y = f.coord(1), p = f.column("pressure");
    double cx = 0, cy = 0;
    for (size_t i : a) cx += x[i], cy += y[i];
    cx /= a.size(), cy /= a.size();
    radius = std::sqrt(a.size() * kDp * kDp / M_PI);
    std::vector<bool> in_a(x.size(), false);
    for (size_t i : a) in_a[i] = true;
    const auto fluid = f.fluid();
    double pin = 0, pout = 0;
    int nin = 0, nout = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      if (!fluid[i]) continue;
      const double r = std::hypot(x[i] - cx, y[i] - cy);
      if (in_a[i] && r < radius - 2 * kH) pin += p[i], ++nin;
      if (!in_a[i] && r > radius + 2 * kH) pout += p[i], ++nout;
    }
    sum += pin / nin - pout / nout;
    ++n;
  }
  return {radius, sum / n};
}

}  // namespace

class Laplace : public OnBackend {};

TEST_P(Laplace, JumpIsLinearInCurvatureAndCalibrated) {
  std::vector<Jump> fit;
  for (double R : {0.08, 0.10, 0.125}) {
    TempDir dir("laplace");
    dir.write("case.toml", drop_case(R, 3.0));
    run_quietly(dir.path(), {}, dir.path() / "out", device());
    fit.push_back(measure(dir.path() / "out", 1.5));
  }
  // least squares dp = a / R + b
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const auto& j : fit) {
    const double x = 1 / j.radius;
    sx += x, sy += j.dp, sxx += x * x, sxy += x * j.dp, syy += j.dp * j.dp;
  }
  const double n = fit.size();
  const double a = (n * sxy - sx * sy) / (n * sxx - sx * sx), b = (sy - a * sx) / n;
  const double r2 = std::pow(n * sxy - sx * sy, 2) / ((n * sxx - sx * sx) * (n * syy - sy * sy));
  const double sigma_cal = PairwiseCalibration::K(2, kDp, kH) * (2 * kLike - 2 * kUnlike) / 2;
  for (const auto& j : fit)
    std::printf("    R = %.4f: jump %.4f Pa, sigma = jump R = %.4f\n", j.radius, j.dp, j.dp * j.radius);
  std::printf("    fit: slope %.4f N/m, intercept %.3f Pa, R^2 %.5f; calibrated sigma %.4f\n", a, b, r2, sigma_cal);
  EXPECT_GE(r2, 0.99);
  EXPECT_NEAR(a, sigma_cal, 0.05 * sigma_cal);

  TempDir dir("laplace-predict");
  dir.write("case.toml", drop_case(0.16, 5.0));
  run_quietly(dir.path(), {}, dir.path() / "out", device());
  const Jump j = measure(dir.path() / "out", 2.5);
  const double predicted = sigma_cal / j.radius;
  std::printf("    R = %.4f: jump %.4f Pa, predicted by the calibrated sigma %.4f Pa (%.2f %%)\n", j.radius, j.dp,
              predicted, 100 * (j.dp / predicted - 1));
  EXPECT_NEAR(j.dp, predicted, 0.05 * predicted);
}
POROSPH_ALL_BACKENDS(Laplace);
