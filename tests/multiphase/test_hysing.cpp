// Hysing et al. 2009 rising bubble, test case 1 (tutorials/rising-bubble/hysing) at a coarse resolution
// (16 particles across the bubble, Verlet integrator): the bubble's centroid at t = 3 within 5 % of the
// benchmark's 1.0813.
#include <cmath>
#include <cstdio>

#include "multiphase/multiphase_support.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

class Hysing : public OnBackend {};

TEST_P(Hysing, CentroidAtThreeSeconds) {
  TempDir dir("hysing");
  run_quietly(source_root() / "tutorials/rising-bubble/hysing",
              {"particles.dp=0.03125", "time.integrator=\"verlet\"", "time.output_interval=0.25"}, dir.path(),
              device());
  double y = 0, v_max = 0, t_vmax = 0;
  for (const auto& f : read_series(dir.path())) {
    const auto bubble = phase_particles(f, 1);
    const auto py = f.coord(1), vy = f.column("velocity", 1), m = f.column("mass");
    double mass = 0, my = 0, mv = 0;
    for (size_t i : bubble) mass += m[i], my += m[i] * py[i], mv += m[i] * vy[i];
    y = my / mass;
    if (mv / mass > v_max) v_max = mv / mass, t_vmax = f.time;
  }
  std::printf(
      "    centroid at t = 3: %.4f (benchmark 1.0813, %+.2f %%); largest rise velocity %.4f at t = %.2f "
      "(benchmark 0.2417 at 0.921, sampled every 0.25 s)\n",
      y, 100 * (y / 1.0813 - 1), v_max, t_vmax);
  EXPECT_NEAR(y, 1.0813, 0.05 * 1.0813);
  EXPECT_LE(max_phase_mass_drift(dir.path()), 1e-14);
}
POROSPH_ALL_BACKENDS(Hysing);
