// Two immiscible fluids driven between plates (PHYSICS.md V3) from the tutorial case at test resolution
// (20 particles across instead of 50): steady profile against Bird-Stewart-Lightfoot within 3 % (relative
// L2), each phase's mass conserved.
#include <cmath>
#include <cstdio>

#include "multiphase/multiphase_support.hpp"
#include "support/analytic.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

// relative L2 error of u_x at the last frame
double steady_error(const std::filesystem::path& out) {
  const auto frames = read_series(out);
  return fluid_error(frames.back(), "velocity", 1,
                     [](double y) { return two_layer_u(y, 0.1, 1000 * 2e-6, 500 * 1e-6, 1e-3); });
}

}  // namespace

class TwoLayer : public OnBackend {};

// t = 0.6 s: the slowest start-up mode (time constant 0.07 s) is down to 2e-4.
TEST_P(TwoLayer, SteadyProfileMatchesBird) {
  for (const std::string mean : {"harmonic", "arithmetic"}) {
    TempDir dir("two-layer");
    run_quietly(
        source_root() / "tutorials/two-layer-poiseuille",
        {"particles.dp=5e-5", "time.end=0.6", "time.output_times=[0.6]", "physics.viscosity_mean=\"" + mean + "\""},
        dir.path(), device());
    const double err = steady_error(dir.path());
    std::printf("    %s mean: steady relative L2 error %.3e, phase mass drift %.1e\n", mean.c_str(), err,
                max_phase_mass_drift(dir.path()));
    EXPECT_LE(err, 0.03) << mean;
    EXPECT_LE(max_phase_mass_drift(dir.path()), 1e-14);
  }
}
POROSPH_ALL_BACKENDS(TwoLayer);
