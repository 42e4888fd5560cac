// Still water in a tank (2D, 0.1 m wide and 0.2 m deep, 40 particles across the depth, walls on three
// sides), started from the hydrostatic densities and run for 3 s (210 times the sound's transit of the
// depth): with Fourtakas' density diffusion the pressure stays hydrostatic and the free surface where it
// was. Molteni's term, the control, diffuses the hydrostatic density gradient at the free surface and the
// bottom: the surface rises (0.30 dp at 3 s on the CPU) and the bottom pressure falls (7 %), a drift that
// grows with time.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

constexpr double kRho0 = 1000, kG = 9.81, kDepth = 0.2, kDp = 0.005;

std::string tank_case(const std::string& diffusion) {
  return R"([case]
dimension = 2
[domain]
min = [-0.015, -0.015]
max = [0.115, 0.3]
[particles]
dp = 0.005
h_over_dp = 1.4142135623730951
[[phases]]
name = "water"
rho0 = 1000.0
c0 = 14.0   # 10 sqrt(g H)
[physics]
gravity = [0.0, -9.81]
laminar_viscosity = false
artificial_viscosity = 0.1
density_diffusion = ")" +
         diffusion + R"("
delta = 0.1
hydrostatic_start = true
[[fluid]]
box = { min = [0.0, 0.0], max = [0.1, 0.2] }
[[wall]]
name = "bottom"
box = { min = [-0.015, -0.015], max = [0.115, 0.0] }
[[wall]]
name = "left"
box = { min = [-0.015, 0.0], max = [0.0, 0.3] }
[[wall]]
name = "right"
box = { min = [0.1, 0.0], max = [0.115, 0.3] }
[time]
end = 3.0
cfl = 0.2
integrator = "verlet"
output_times = [3.0]
)";
}

struct StillWater {
  double pressure_error;  // relative L2 error of p against rho0 g (H - y) over the fluid
  double surface_rise;    // of the highest fluid particle, in dp
};

StillWater still_water(const std::string& diffusion, const std::string& device) {
  TempDir dir("still");
  dir.write("case.toml", tank_case(diffusion));
  run_quietly(dir.path(), {}, dir.path() / "out", device);
  const auto frames = read_series(dir.path() / "out");
  EXPECT_EQ(frames.size(), 2u);
  const auto surface = [](const Frame& fr) {
    const auto fluid = fr.fluid();
    const auto y = fr.coord(1);
    double top = 0;
    for (size_t i = 0; i < y.size(); ++i)
      if (fluid[i]) top = std::max(top, y[i]);
    return top;
  };
  StillWater r{};
  if (frames.size() < 2) return r;
  r.pressure_error = fluid_error(frames.back(), "pressure", 1, [](double y) { return kRho0 * kG * (kDepth - y); });
  r.surface_rise = (surface(frames.back()) - surface(frames.front())) / kDp;
  std::printf("    %s: pressure error %.3e, surface rise %.3f dp after 3 s\n", diffusion.c_str(), r.pressure_error,
              r.surface_rise);
  return r;
}

}  // namespace

class StillWaterTank : public OnBackend {};

TEST_P(StillWaterTank, FourtakasDiffusionKeepsItHydrostatic) {
  // Measured on the CPU: 2.4 % (the equilibrium of the SPH pressure against the Adami walls at 40
  // particles per depth, the same as with no density diffusion at all) and 0.018 dp; Molteni's 4.2 % and
  // 0.30 dp.
  constexpr double kPressureTol = 0.03;
  const StillWater fourtakas = still_water("fourtakas", device());
  EXPECT_LT(fourtakas.pressure_error, kPressureTol);
  EXPECT_LT(std::abs(fourtakas.surface_rise), 0.06);
  const StillWater molteni = still_water("molteni", device());
  EXPECT_GT(molteni.pressure_error, kPressureTol);
  EXPECT_GT(molteni.surface_rise, 0.15);
}
POROSPH_ALL_BACKENDS(StillWaterTank);
