// A static interface at density ratio 1000:1 (water and air, the seed's S2 settings scaled down): a
// water drop of radius 5 dp in air, periodic box, no gravity, pairwise forces s_ww = s_aa = 1e-3,
// s_wa = 1e-7, sound speeds 10 and 90, artificial viscosity 0.05. After a settling time of 0.3 s the
// largest speed must stay below 1e-3 of the water's sound speed, and each phase's mass is conserved to
// round-off.
#include <cmath>
#include <cstdio>

#include "multiphase/multiphase_support.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

const char* kCase = R"([case]
dimension = 2
[domain]
min = [0.0, 0.0]
max = [0.1, 0.1]
periodic = ["x", "y"]
[particles]
dp = 0.005
[[phases]]
name = "water"
rho0 = 1000.0
c0 = 10.0
nu = 1e-6
[[phases]]
name = "air"
rho0 = 1.0
c0 = 90.0
nu = 1.5e-5
[physics]
pressure_form = "colagrossi"
continuity_form = "colagrossi"
artificial_viscosity = 0.05
background_pressure = 10.0
[[pairwise]]
between = ["water", "water"]
strength = 1e-3
[[pairwise]]
between = ["air", "air"]
strength = 1e-3
[[pairwise]]
between = ["water", "air"]
strength = 1e-7
[[fluid]]
phase = "air"
box = { min = [0.0, 0.0], max = [0.1, 0.1] }
[[fluid]]
phase = "water"
sphere = { centre = [0.05, 0.05], radius = 0.025 }
[time]
end = 0.6
output_interval = 0.05
history_every = 500
)";

}  // namespace

class StaticInterface : public OnBackend {};

TEST_P(StaticInterface, DropAt1000To1StaysAtRest) {
  TempDir dir("static-1000");
  dir.write("case.toml", kCase);
  run_quietly(dir.path(), {}, dir.path() / "out", device());
  double v_water = 0, v_air = 0;
  for (const auto& f : read_series(dir.path() / "out")) {
    if (f.time < 0.3) continue;
    const auto vx = f.column("velocity", 0), vy = f.column("velocity", 1);
    for (int ph : {0, 1})
      for (size_t i : phase_particles(f, ph))
        (ph == 0 ? v_water : v_air) = std::max(ph == 0 ? v_water : v_air, std::hypot(vx[i], vy[i]));
  }
  const double drift = max_phase_mass_drift(dir.path() / "out");
  std::printf(
      "    after 0.3 s: largest speed %.3e m/s in water (%.2e c_water), %.3e m/s in air (%.2e c_air); "
      "phase mass drift %.1e\n",
      v_water, v_water / 10, v_air, v_air / 90, drift);
  EXPECT_LT(std::max(v_water, v_air), 1e-3 * 10.0);
  EXPECT_LE(drift, 1e-14);
}
POROSPH_ALL_BACKENDS(StaticInterface);
