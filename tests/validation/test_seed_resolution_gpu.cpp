// The tutorials at the seed's resolution (50 particles across) on the GPU's float build: relative L2
// error of u_x(y) <= 1 % at every output time. Too slow for a CPU test run (a minute each); the CPU
// figures come from the tutorials' Allrun.
#include <gtest/gtest.h>
#include <cmath>

#include <cstdio>

#include "support/analytic.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

template <class Exact>
void check(const std::string& tutorial, Exact exact) {
  if (!device_usable("cuda")) GTEST_SKIP() << "no CUDA GPU";
  TempDir dir(tutorial + "-seed");
  run_quietly(source_root() / "tutorials" / tutorial, {}, dir.path(), "cuda");
  const auto frames = read_series(dir.path());
  ASSERT_EQ(frames.size(), 6u);
  for (const auto& fr : frames) {
    if (fr.time == 0) continue;
    const double err = fluid_error(fr, "velocity", 1, [&](double y) { return exact(y, fr.time); });
    std::printf("    %s (GPU, float) t = %-8g relative L2 error %.3e\n", tutorial.c_str(), fr.time, err);
    EXPECT_LE(err, 0.01) << "t = " << fr.time;
  }
}

}  // namespace

TEST(SeedResolutionGpu, Poiseuille) {
  check("poiseuille", [](double y, double t) { return poiseuille_u(y, t, 1e-4, 1e-6, 1e-3); });
}
TEST(SeedResolutionGpu, Couette) {
  check("couette", [](double y, double t) { return couette_u(y, t, 1e-4, 1e-6, 1e-3); });
}
