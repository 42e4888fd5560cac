// The Verlet skin (neighbours.skin, CellGrid::skin) on each backend: particles that keep the cells of
// their last sort for several steps give the flow of a sort every step, to round-off, and the sorts are
// redone as the particles drift.
#include <cmath>
#include <cstdio>

#include "backends/backend.hpp"
#include "case/particle_builder.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

struct SkinRun {
  ParticleSet end;
  uint64_t sorts = 0;
  double mass_drift = 0;
};

// `steps` fixed steps of the case with the overrides; the state at the end in id order.
SkinRun run_steps(const std::filesystem::path& dir, std::vector<std::string> overrides, const std::string& device,
                  int steps) {
  const CaseConfig cfg = read_case(dir, overrides);
  const ParticleSet ps = build_particles(cfg);
  auto be = make_backend(cfg.physics, BackendOptions{device, 2, 0});
  be->upload(ps);
  const double m0 = be->totals().mass[0];
  SkinRun r;
  for (int s = 0; s < steps; ++s) {
    const StepStats st = be->step(cfg.time.dt_fixed);
    EXPECT_EQ(st.non_finite + st.lost, 0u) << "step " << s;
  }
  r.sorts = be->sorts();
  r.mass_drift = std::abs(be->totals().mass[0] - m0) / m0;
  be->download(r.end);
  return r;
}

// Relative L2 difference of the fluid's velocities, and the largest difference of a fluid position.
void compare(const SkinRun& a, const SkinRun& b, int dim, double& dv, double& dx) {
  double num = 0, den = 0;
  dx = 0;
  for (size_t i = 0; i < a.end.size(); ++i) {
    if (!Tag::is_fluid(a.end.tag[i])) continue;
    for (int d = 0; d < dim; ++d) {
      const double va = a.end.vel[d][i], vb = b.end.vel[d][i];
      num += (va - vb) * (va - vb);
      den += va * va;
      dx = std::max(dx, std::abs(a.end.pos[d][i] - b.end.pos[d][i]));
    }
  }
  dv = std::sqrt(num / den);
}

}  // namespace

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
  const SkinRun every = run_steps(dir, base, device(), kSteps);
  const SkinRun skin = run_steps(dir, skinned, device(), kSteps);
  double dv = 0, dx = 0;
  compare(every, skin, 2, dv, dx);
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
