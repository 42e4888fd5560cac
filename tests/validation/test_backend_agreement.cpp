// The float backends against the double CPU backend on the same case and the same number of steps:
// channel flows at test resolution and the 3D dam break, velocities compared particle by particle (by id).
#include <gtest/gtest.h>

#include <cstdio>

#include "case/particle_builder.hpp"
#include "support/fixed_steps.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

// Relative L2 difference of v after `steps` fixed steps of a case on two backends.
double velocity_difference(const std::filesystem::path& dir, const std::vector<std::string>& overrides,
                           const BackendOptions& a, const BackendOptions& b, int steps, double* mass_drift_b) {
  const CaseConfig cfg = read_case(dir, overrides);
  const ParticleSet ps = build_particles(cfg);
  const FixedSteps ra = run_fixed_steps(cfg, ps, a, steps), rb = run_fixed_steps(cfg, ps, b, steps);
  *mass_drift_b = rb.mass_drift;
  return fluid_difference(ra.end, rb.end, cfg.physics.dim).velocity;
}

// A channel case at test resolution.
double velocity_difference(const std::string& tutorial, const BackendOptions& a, const BackendOptions& b, int steps,
                           double* mass_drift_b) {
  return velocity_difference(source_root() / "tutorials" / tutorial, {"particles.dp=5e-5", "time.dt=1.5e-5"}, a, b,
                             steps, mass_drift_b);
}

double velocity_difference(const std::string& tutorial, const std::string& a, const std::string& b, int steps,
                           double* mass_drift_b) {
  return velocity_difference(tutorial, BackendOptions{a, 2, 0}, BackendOptions{b, 2, 0}, steps, mass_drift_b);
}

// The first 10 steps (2 ms) of the 3D dam break's collapse at dp = 0.02 (25 k particles; CFL 0.2). Its
// pressure waves amplify a difference of float round-off (cpu-float, x order against arrival order:
// 1.6e-8 after 1 step, 1.8e-7 after 20, 5.2e-6 after 50, 8.1e-5 after 200), so a longer run could not
// tell a missed pair from round-off.
double dambreak3d_difference(const BackendOptions& a, const BackendOptions& b, double* mass_drift_b) {
  return velocity_difference(source_root() / "bench" / "dambreak3d", {"particles.dp=0.02", "time.dt=2e-4"}, a, b, 10,
                             mass_drift_b);
}

}  // namespace

// The GPU's storage and precision (float, cell-relative positions) run on the CPU agree with double.
TEST(BackendAgreement, CpuFloatMatchesCpuDouble) {
  double drift = 0;
  const double diff = velocity_difference("poiseuille", "cpu", "cpu-float", 1000, &drift);
  std::printf("    cpu-float vs cpu after 1000 steps: relative L2 difference of v %.3e, mass drift %.1e\n", diff,
              drift);
  EXPECT_LT(diff, 1e-5);
  EXPECT_EQ(drift, 0.0);  // particle masses never change
}

TEST(BackendAgreement, CudaMatchesCpuDouble) {
  if (!device_usable("cuda")) GTEST_SKIP() << "no CUDA GPU";
  double drift = 0;
  const double diff = velocity_difference("poiseuille", "cpu", "cuda", 1000, &drift);
  std::printf("    cuda vs cpu after 1000 steps: relative L2 difference of v %.3e, mass drift %.1e\n", diff, drift);
  EXPECT_LT(diff, 1e-5);
  EXPECT_EQ(drift, 0.0);
}

TEST(BackendAgreement, CudaMatchesCpuFloat) {
  if (!device_usable("cuda")) GTEST_SKIP() << "no CUDA GPU";
  double drift = 0;
  const double diff = velocity_difference("couette", "cpu-float", "cuda", 1000, &drift);
  std::printf("    cuda vs cpu-float after 1000 steps: relative L2 difference of v %.3e\n", diff);
  EXPECT_LT(diff, 1e-5);
}

// The row masks change only when a pair's test runs, not which pairs are summed or in what order: the
// same state bit for bit after many steps. The x order sums the same pairs in another order (round-off).
TEST(BackendAgreement, CpuFloatLoopVariantsGiveThePlainLoopsState) {
  BackendOptions plain{"cpu-float", 2, 0}, masks = plain, ordered = plain;
  masks.row_masks = true;
  ordered.x_order = true;
  double drift = 0;
  EXPECT_EQ(velocity_difference("poiseuille", plain, masks, 200, &drift), 0.0);
  const double diff = velocity_difference("poiseuille", plain, ordered, 200, &drift);
  std::printf("    cpu-float in x order vs arrival order after 200 steps: relative L2 difference of v %.3e\n", diff);
  EXPECT_LT(diff, 1e-5);
  EXPECT_EQ(drift, 0.0);
}

// The 3D sweeps: the x-ordered walk (the CUDA backend's default in 3D) against arrival order on the CPU,
// and the CUDA backend against the CPU's float path, on the 3D dam break.
TEST(BackendAgreement, CpuFloatXOrderIn3D) {
  BackendOptions plain{"cpu-float", 2, 0}, ordered = plain;
  plain.x_order = false;
  ordered.x_order = true;
  double drift = 0;
  const double diff = dambreak3d_difference(plain, ordered, &drift);
  std::printf(
      "    3D dam break, cpu-float in x order vs arrival order after 10 steps: relative L2 difference of v "
      "%.3e\n",
      diff);
  EXPECT_LT(diff, 1e-6);
  EXPECT_EQ(drift, 0.0);
}

TEST(BackendAgreement, CudaMatchesCpuFloatIn3D) {
  if (!device_usable("cuda")) GTEST_SKIP() << "no CUDA GPU";
  double drift = 0;
  const double diff = dambreak3d_difference(BackendOptions{"cpu-float", 2, 0}, BackendOptions{"cuda", 2, 0}, &drift);
  std::printf(
      "    3D dam break, cuda (cells in x order) vs cpu-float after 10 steps: relative L2 difference of v "
      "%.3e, mass drift %.1e\n",
      diff, drift);
  EXPECT_LT(diff, 1e-6);
  EXPECT_EQ(drift, 0.0);
}

// Positions in double are absolute, and both loops need them relative to their cell: asking the double
// backend for them is an error, not a silent run of the plain loop under the variant's name.
TEST(BackendAgreement, CpuFloatLoopVariantsRefusedByCpuDouble) {
  const CaseConfig cfg = read_case(source_root() / "tutorials" / "poiseuille", {"particles.dp=5e-5"});
  BackendOptions opt{"cpu", 1, 0};
  opt.row_masks = true;
  EXPECT_THROW(make_backend(cfg.physics, opt), std::invalid_argument);
  opt.row_masks = false;
  opt.x_order = true;
  EXPECT_THROW(make_backend(cfg.physics, opt), std::invalid_argument);
}
