// The Verlet skin (neighbours.skin, CellGrid::skin) on each backend: particles that keep the cells of
// their last sort for several steps give the flow of a sort every step, to round-off, and the sorts are
// redone as the particles drift.
#include <cstdio>

#include "support/fixed_steps.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

class Skin : public OnBackend {};

// The 2D dam break's column launched at 2 m/s along x (dp = 0.02, 5000 fluid particles, 30 steps of
// 6e-5 s) while it collapses. With a skin of 0.02 of the support a particle leaves its cell by more than
// half of it within a few steps, so the run re-sorts several times. Between the sorts the particles keep
// their keys while they move, and the result must be the flow of a sort every step up to the round-off of
// another order of the pairs (measured: double 3e-16 in v, float 5e-7). That the pairs themselves are all
// found is checked against brute force in test_neighbours (Neighbours.SkinKeepsThePairsOfDriftedParticles):
// a pair missed near the edge of the support, where the kernel's gradient vanishes, would hardly show here.
TEST_P(Skin, LaunchedDamBreakGivesTheFlowOfASortEveryStep) {
  const auto dir = source_root() / "bench" / "dambreak2d";
  const std::vector<std::string> base{"particles.dp=0.02", "time.dt=6e-5",
                                      "fluid=[{box = {min = [0.0, 0.0], max = [1.0, 2.0]}, velocity = [2.0, 0.0]}]"};
  constexpr int kSteps = 30;
  auto skinned = base;
  skinned.push_back("neighbours.skin=0.02");
  const BackendOptions opt{device(), 2, 0};
  const FixedSteps every = run_fixed_steps(dir, base, opt, kSteps);
  const FixedSteps skin = run_fixed_steps(dir, skinned, opt, kSteps);
  const auto [dv, dx] = fluid_difference(every.end, skin.end, 2);
  std::printf("    %s: %llu sorts in %d steps with the skin; relative L2 difference of v %.3e, largest of x %.3e m\n",
              device().c_str(), static_cast<unsigned long long>(skin.sorts), kSteps, dv, dx);
  EXPECT_EQ(every.sorts, static_cast<uint64_t>(kSteps) + 1);
  EXPECT_GE(skin.sorts, 3u);
  EXPECT_LT(skin.sorts, static_cast<uint64_t>(kSteps) / 3);
  const bool dbl = device() == "cpu";
  EXPECT_LT(dv, dbl ? 1e-10 : 1e-5);
  EXPECT_LT(dx, dbl ? 1e-12 : 1e-6);
  EXPECT_EQ(skin.mass_drift, 0.0);
}
POROSPH_ALL_BACKENDS(Skin);
