// A uniform fluid at rest in a fully periodic box stays at rest: no spurious velocity beyond round-off.
#include <cmath>

#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

std::string box_case(int dim) {
  const std::string v = dim == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]";
  const std::string V = dim == 2 ? "[0.02, 0.02]" : "[0.02, 0.02, 0.02]";
  return "[case]\ndimension = " + std::to_string(dim) + "\n[domain]\nmin = " + v + "\nmax = " + V +
         "\nperiodic = " + (dim == 2 ? "[\"x\", \"y\"]" : "[\"x\", \"y\", \"z\"]") +
         "\n[particles]\ndp = 0.001\n[[phases]]\nname = \"water\"\nrho0 = 1000.0\nc0 = 10.0\nnu = 1e-6\n"
         "[physics]\nartificial_viscosity = 0.02\ndensity_diffusion = \"molteni\"\n"
         "[[fluid]]\nbox = { min = " +
         v + ", max = " + V + " }\n[time]\nend = 0.01\noutput_times = [0.01]\n";
}

}  // namespace

class RestBox : public OnBackend {};

TEST_P(RestBox, StaysAtRest) {
  for (int dim : {2, 3}) {
    TempDir dir("rest");
    dir.write("case.toml", box_case(dim));
    const auto sum = run_quietly(dir.path(), {}, dir.path() / "out", device());
    ASSERT_GT(sum.steps, 20u);
    const auto frames = read_series(dir.path() / "out");
    ASSERT_EQ(frames.size(), 2u);
    double vmax = 0, drho = 0;
    for (int d = 0; d < dim; ++d)
      for (double v : frames.back().column("velocity", d)) vmax = std::max(vmax, std::abs(v));
    for (double r : frames.back().column("density")) drho = std::max(drho, std::abs(r - 1000.0));
    // round-off of the pair sums: |v| << c0 (10 m/s), density at 1000 to ~1e-10 relative
    const double tol_v = device() == "cpu" ? 1e-12 : 1e-5;
    const double tol_rho = device() == "cpu" ? 1e-9 : 1e-2;
    EXPECT_LT(vmax, tol_v) << dim << "D";
    EXPECT_LT(drho, tol_rho) << dim << "D";
  }
}
POROSPH_ALL_BACKENDS(RestBox);
