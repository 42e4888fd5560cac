// Adaptive smoothing length (Sigalotti et al. 2006) on a water column at rest with a free surface:
// h grows where the support is truncated (the surface: a smaller pilot density), stays at the
// geometric-mean level in the bulk, and the column stays at rest with its mass conserved.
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
min = [0.0, -0.02]
max = [0.1, 0.15]
periodic = ["x"]
[particles]
dp = 0.005
[[phases]]
name = "water"
rho0 = 1000.0
c0 = 20.0
nu = 1e-6
[physics]
gravity = [0.0, -9.81]
artificial_viscosity = 0.05
hydrostatic_start = true
[smoothing_length]
adaptive = true
[[fluid]]
box = { min = [0.0, 0.0], max = [0.1, 0.1] }
[[wall]]
name = "bottom"
plate = { axis = "y", at = 0.0, side = "below" }
[time]
end = 0.3
output_interval = 0.1
)";

}  // namespace

class AdaptiveH : public OnBackend {};

TEST_P(AdaptiveH, FreeSurfaceColumnAtRest) {
  TempDir dir("adaptive-h");
  dir.write("case.toml", kCase);
  run_quietly(dir.path(), {}, dir.path() / "out", device());
  const auto frames = read_series(dir.path() / "out");
  const auto& f = frames.back();
  const auto y = f.coord(1), h = f.column("smoothing_length"), vx = f.column("velocity", 0),
             vy = f.column("velocity", 1);
  const auto fluid = f.fluid();
  double y_top = 0;
  for (size_t i = 0; i < y.size(); ++i)
    if (fluid[i]) y_top = std::max(y_top, y[i]);
  double h_top = 0, h_bulk = 0, v_max = 0;
  int n_top = 0, n_bulk = 0;
  for (size_t i = 0; i < y.size(); ++i) {
    if (!fluid[i]) continue;
    if (y[i] > y_top - 1e-3) h_top += h[i], ++n_top;
    if (y[i] > 0.03 && y[i] < 0.06) h_bulk += h[i], ++n_bulk;
    v_max = std::max(v_max, std::hypot(vx[i], vy[i]));
  }
  h_top /= n_top * 0.01;
  h_bulk /= n_bulk * 0.01;
  std::printf("    h/h0: %.4f at the surface, %.4f in the bulk; largest speed %.2e m/s\n", h_top, h_bulk, v_max);
  EXPECT_GT(h_top, 1.1);
  EXPECT_NEAR(h_bulk, 1.0, 0.03);
  EXPECT_LT(v_max, 1e-2 * std::sqrt(9.81 * 0.1));  // 1 % of the long-wave speed
  EXPECT_LE(max_phase_mass_drift(dir.path() / "out"), 1e-14);
}
POROSPH_ALL_BACKENDS(AdaptiveH);
