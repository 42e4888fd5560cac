// Start-up Poiseuille and Couette flow (PHYSICS.md V1, V2) from the tutorial cases at test resolution
// (20 particles across instead of 50): relative L2 error of u_x(y) against the series <= 3 % at every
// output time, and fluid mass conserved.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "support/analytic.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

constexpr double kL = 1e-3, kNu = 1e-6;

template <class Exact>
void check_profiles(const std::filesystem::path& out, Exact exact, double tolerance) {
  const auto frames = read_series(out);
  ASSERT_EQ(frames.size(), 6u);  // t = 0 and the five comparison times
  for (const auto& fr : frames) {
    if (fr.time == 0) continue;
    const double err = fluid_error(fr, "velocity", 1, [&](double y) { return exact(y, fr.time); });
    EXPECT_LE(err, tolerance) << "t = " << fr.time;
    std::printf("    t = %-8g relative L2 error %.3e\n", fr.time, err);
  }
}

// Mass of the fluid from history.csv: first and last rows agree to round-off.
void check_mass(const std::filesystem::path& out) {
  std::ifstream in(out / "history.csv");
  std::string header, line, first, last;
  std::getline(in, header);
  std::getline(in, first);
  last = first;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  auto column = [](const std::string& row, int k) {
    size_t at = 0;
    for (int i = 0; i < k; ++i) at = row.find(',', at) + 1;
    return std::stod(row.substr(at));
  };
  EXPECT_NEAR(column(last, 4), column(first, 4), 1e-12 * column(first, 4));
}

const std::vector<std::string> kTestResolution{"particles.dp=5e-5"};

}  // namespace

class ChannelFlow : public OnBackend {};

TEST_P(ChannelFlow, Poiseuille) {
  TempDir dir("poiseuille");
  run_quietly(source_root() / "tutorials/poiseuille", kTestResolution, dir.path(), device());
  check_profiles(
      dir.path(), [](double y, double t) { return poiseuille_u(y, t, 1e-4, kNu, kL); }, 0.03);
  check_mass(dir.path());
}

TEST_P(ChannelFlow, Couette) {
  TempDir dir("couette");
  run_quietly(source_root() / "tutorials/couette", kTestResolution, dir.path(), device());
  check_profiles(
      dir.path(), [](double y, double t) { return couette_u(y, t, 1e-4, kNu, kL); }, 0.03);
  check_mass(dir.path());
}
// The one-sweep Verlet integrator on the same case.
TEST_P(ChannelFlow, PoiseuilleVerlet) {
  TempDir dir("poiseuille-verlet");
  auto overrides = kTestResolution;
  overrides.push_back("time.integrator=\"verlet\"");
  run_quietly(source_root() / "tutorials/poiseuille", overrides, dir.path(), device());
  check_profiles(
      dir.path(), [](double y, double t) { return poiseuille_u(y, t, 1e-4, kNu, kL); }, 0.03);
  check_mass(dir.path());
}
POROSPH_ALL_BACKENDS(ChannelFlow);
