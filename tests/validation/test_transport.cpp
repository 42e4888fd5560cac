// Species transport (PHYSICS.md §4, V4, V5, V6; the seed's future-work reactions) from the tutorial cases
// at test resolution, on every backend:
//   slab diffusion           relative L2 error of C(z) <= 2 % at two times; species total conserved
//   two media (D jump)       relative L2 error <= 3 % against the continuous-flux solution
//   fixed-value wall         erfc profile from a wall held at C_w, relative L2 error <= 1 %
//   decay and chain          C0 exp(-lambda t) to 1e-4 up to three half-lives; Bateman to 1e-3
//   miscible disc            mixed density within 0.5 % of the seed's 972.8 kg/m^3; mass conserved
//   bimolecular, well mixed  1/C - 1/C0 = k t to 1e-3
//   reaction front           C_A + C_P and C_B + C_P diffuse as if nothing reacted (equal D): erfc to 2 %
// Conservation to round-off: 1e-12 relative on the double CPU backend, 1e-5 where concentrations and
// masses are stored in float (cpufloat, cuda; the step's float rounding is a random walk of ~1e-7).
#include <cmath>
#include <cstdio>

#include "support/transport_analytic.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

const std::filesystem::path kTutorials = source_root() / "tutorials";

// These cases hold 144 to 2400 particles: two OpenMP threads gain little over the ~20 parallel regions
// of a step, and on a busy machine their barriers cost far more (a 1 s test took 20 s at load 4 on 2 cores).
constexpr int kThreads = 1;

// Largest relative change of a history column over the run.
double drift(const std::vector<double>& v) {
  double d = 0;
  for (double x : v) d = std::max(d, std::abs(x - v.front()));
  return d / std::abs(v.front());
}

double fluid_mean(const Frame& fr, const std::string& name) {
  const auto c = fr.column(name);
  const auto fluid = fr.fluid();
  double s = 0;
  size_t n = 0;
  for (size_t i = 0; i < c.size(); ++i)
    if (fluid[i]) s += c[i], ++n;
  return s / n;
}

}  // namespace

class Transport : public OnBackend {
 protected:
  double conservation_tolerance() const { return device() == "cpu" ? 1e-12 : 1e-5; }
};

TEST_P(Transport, SlabDiffusion) {
  TempDir dir("slab");
  run_quietly(kTutorials / "diffusion-slab",
              {"particles.dp=0.01", "domain.max=[0.12, 1.0]", "time.output_times=[0.25, 1.0]"}, dir.path(), device(),
              kThreads);
  const auto frames = read_series(dir.path());
  ASSERT_EQ(frames.size(), 3u);
  for (const auto& fr : frames) {
    if (fr.time == 0) continue;
    const double err =
        fluid_error(fr, "C.tracer", 1, [&](double z) { return slab_c(z, fr.time, 0.01, 0.45, 0.55, 1.0); });
    std::printf("    t = %-5g relative L2 error %.3e\n", fr.time, err);
    EXPECT_LE(err, 0.02) << "t = " << fr.time;
  }
  const auto h = read_history(dir.path());
  const double d = drift(h.at("species_tracer"));
  std::printf("    species total drift %.2e\n", d);
  EXPECT_LE(d, conservation_tolerance());
}

TEST_P(Transport, TwoMediaWithDifferentD) {
  TempDir dir("two-media");
  run_quietly(kTutorials / "diffusion-slab/two-media.toml", {"particles.dp=0.01", "domain.max=[1.0, 0.12]"}, dir.path(),
              device(), kThreads);
  for (const auto& fr : read_series(dir.path())) {
    if (fr.time == 0) continue;
    const double err = fluid_error(
        fr, "C.tracer", 0, [&](double x) { return two_media_c(x, fr.time, 0.01, 0.0025); },
        [](double x) { return std::abs(x) < 0.4; });
    std::printf("    t = %-5g relative L2 error %.3e\n", fr.time, err);
    EXPECT_LE(err, 0.03) << "t = " << fr.time;
  }
}

TEST_P(Transport, FixedConcentrationWall) {
  TempDir dir("fixed-wall");
  dir.write("case.toml", R"([case]
dimension = 2
[domain]
min = [-0.04, 0.0]
max = [1.0, 0.12]
periodic = ["y"]
[particles]
dp = 0.01
[[phases]]
name = "water"
rho0 = 1000.0
c0 = 1.0
nu = 1.0e-6
[[species]]
name = "s"
D = 0.01
[[fluid]]
box = { min = [0.0, 0.0], max = [1.0, 0.12] }
[[wall]]
name = "source"
plate = { axis = "x", at = 0.0, side = "below" }
concentration = { s = 1.0 }
[time]
end = 1.0
output_times = [0.25, 1.0]
)");
  run_quietly(dir.path(), {}, dir.path() / "out", device(), kThreads);
  for (const auto& fr : read_series(dir.path() / "out")) {
    if (fr.time == 0) continue;
    const double err = fluid_error(
        fr, "C.s", 0, [&](double x) { return std::erfc(x / (2 * std::sqrt(0.01 * fr.time))); },
        [](double x) { return x < 0.6; });
    std::printf("    t = %-5g relative L2 error %.3e\n", fr.time, err);
    EXPECT_LE(err, 0.01) << "t = " << fr.time;
  }
}

TEST_P(Transport, DecayAndChain) {
  TempDir dir("decay");
  run_quietly(kTutorials / "decay-chain", {}, dir.path(), device(), kThreads);
  const std::vector<double> lambda{0.1, 0.01, 0.001};
  const double three_half_lives = 3 * std::log(2.0) / lambda[0];
  for (const auto& fr : read_series(dir.path())) {
    if (fr.time == 0) continue;
    const auto ref = bateman_c(fr.time, lambda);
    double err[3];
    for (int n = 0; n < 3; ++n) {
      err[n] = std::abs(fluid_mean(fr, "C.nuclide" + std::to_string(n + 1)) - ref[n]) / ref[n];
      EXPECT_LE(err[n], 1e-3) << "member " << n + 1 << " at t = " << fr.time;
    }
    if (fr.time <= three_half_lives * (1 + 1e-9)) {
      EXPECT_LE(err[0], 1e-4) << "single decay at t = " << fr.time;
    }
    std::printf("    t = %-8.4g relative errors %.2e %.2e %.2e\n", fr.time, err[0], err[1], err[2]);
  }
}

TEST_P(Transport, MiscibleDiscMixesToTheVolumeWeightedDensity) {
  for (const std::string integrator : {"symplectic", "verlet"}) {
    TempDir dir("miscible");
    run_quietly(kTutorials / "miscible-mixing", {"time.integrator=\"" + integrator + "\""}, dir.path(), device(),
                kThreads);
    const auto frames = read_series(dir.path());
    const Frame& last = frames.back();
    const auto rho = last.column("density");
    const auto fluid = last.fluid();
    double lo = 1e300, hi = -1e300, mean = 0, vmax = 0;
    size_t n = 0;
    const auto vx = last.column("velocity", 0), vy = last.column("velocity", 1);
    for (size_t i = 0; i < rho.size(); ++i) {
      if (!fluid[i]) continue;
      lo = std::min(lo, rho[i]), hi = std::max(hi, rho[i]);
      mean += rho[i], ++n;
      vmax = std::max(vmax, std::hypot(vx[i], vy[i]));
    }
    mean /= n;  // every particle keeps the volume dp^2: the plain mean is the volume-weighted one
    const double seed = (0.015708 * 800 + 0.1 * 1000) / 0.115708;
    const double mass_drift = drift(read_history(dir.path()).at("mass_water"));
    std::printf("    %s: mean density %.4f (seed %.2f), spread %.3g kg/m^3, |v| <= %.1e, mass drift %.1e\n",
                integrator.c_str(), mean, seed, hi - lo, vmax, mass_drift);
    EXPECT_NEAR(mean, seed, 0.005 * seed);
    EXPECT_LT(hi - lo, 0.1);  // mixed: 200 kg/m^3 apart at t = 0
    EXPECT_LT(vmax, 1e-3);    // mixing leaves the pressure, hence the fluid, at rest
    EXPECT_LE(mass_drift, conservation_tolerance());
  }
}

TEST_P(Transport, BimolecularWellMixed) {
  TempDir dir("bimolecular");
  run_quietly(kTutorials / "reaction-ab", {}, dir.path(), device(), kThreads);
  for (const auto& fr : read_series(dir.path())) {
    if (fr.time == 0) continue;
    const double ca = fluid_mean(fr, "C.A"), cp = fluid_mean(fr, "C.P");
    const double err = std::abs((1 / ca - 1) - fr.time) / fr.time;  // k = 1, C0 = 1
    std::printf("    t = %-5g 1/C - 1/C0 = %.6f, relative error %.2e\n", fr.time, 1 / ca - 1, err);
    EXPECT_LE(err, 1e-3);
    EXPECT_NEAR(ca + cp, 1.0, 1e-5);  // every A lost is a P gained
  }
}

TEST_P(Transport, ReactionFrontConservedCombinations) {
  TempDir dir("front");
  run_quietly(kTutorials / "reaction-ab/front.toml",
              {"particles.dp=0.01", "domain.max=[0.5, 0.12]", "time.end=1.0", "time.output_times=[1.0]",
               "time.reaction_factor=0.05"},  // the combinations do not depend on the reaction's accuracy
              dir.path(), device(), kThreads);
  const Frame fr = read_series(dir.path()).back();  // a copy: the series is a temporary
  const auto x = fr.coord(0);
  const auto a = fr.column("C.A"), b = fr.column("C.B"), p = fr.column("C.P");
  const auto fluid = fr.fluid();
  const double s = 2 * std::sqrt(1e-3 * fr.time);
  double num_a = 0, num_b = 0, den = 0, produced = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!fluid[i] || std::abs(x[i]) > 0.25) continue;
    const double ea = 0.5 * std::erfc(x[i] / s), eb = 0.5 * std::erfc(-x[i] / s);
    num_a += (a[i] + p[i] - ea) * (a[i] + p[i] - ea);
    num_b += (b[i] + p[i] - eb) * (b[i] + p[i] - eb);
    den += ea * ea;
    produced += p[i];
  }
  const double err_a = std::sqrt(num_a / den), err_b = std::sqrt(num_b / den);
  std::printf("    C_A + C_P: %.3e, C_B + C_P: %.3e relative L2 error against erfc; sum of C_P %.3g\n", err_a, err_b,
              produced);
  EXPECT_LE(err_a, 0.02);
  EXPECT_LE(err_b, 0.02);
  EXPECT_GT(produced, 1.0);  // the reaction ran
}

POROSPH_ALL_BACKENDS(Transport);
