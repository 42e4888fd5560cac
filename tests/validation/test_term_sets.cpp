// The fluid sweeps built for a fixed term set (sph/term_set.hpp) give the sums of the sweep that reads
// every switch from the case: a dam break (free surface) and Poiseuille start-up (viscous) stepped with
// each, on each backend. And a case takes a fixed set only when every switch matches.
#include <cmath>
#include <cstdio>

#include "backends/backend.hpp"
#include "case/particle_builder.hpp"
#include "sph/make_params.hpp"
#include "sph/term_set.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

struct CaseRun {
  std::filesystem::path dir;
  std::vector<std::string> overrides;
  int steps;
  double v_max;  // bound of a healthy run's speed
  TermSet set;   // the fixed set the case takes
};

// Relative L2 differences of fluid velocity and of density - rho0 after the steps, fixed set against
// generic sweep.
void difference(const CaseRun& c, const std::string& device, double& dv, double& drho) {
  const CaseConfig cfg = read_case(c.dir, c.overrides);
  ASSERT_EQ(term_set_of(make_sph_params<2, double>(cfg.physics)), c.set);
  const ParticleSet ps = build_particles(cfg);
  ParticleSet out[2];
  for (int k = 0; k < 2; ++k) {
    BackendOptions opt{device, 2, 0};
    opt.generic_terms = k == 1;
    auto be = make_backend(cfg.physics, opt);
    be->upload(ps);
    StepStats st;
    for (int s = 0; s < c.steps; ++s) st = be->step(cfg.time.dt_fixed);
    // a run that blew up would compare noise
    ASSERT_TRUE(std::isfinite(st.v_max2) && st.v_max2 < c.v_max * c.v_max) << c.dir << ": |v| " << std::sqrt(st.v_max2);
    be->download(out[k]);
  }
  const double rho0 = cfg.physics.phases[0].rho0;
  double nv = 0, dv2 = 0, nr = 0, dr2 = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (!Tag::is_fluid(ps.tag[i])) continue;
    for (int d = 0; d < 2; ++d) {
      nv += out[1].vel[d][i] * out[1].vel[d][i];
      dv2 += std::pow(out[0].vel[d][i] - out[1].vel[d][i], 2);
    }
    nr += std::pow(out[1].rho[i] - rho0, 2);
    dr2 += std::pow(out[0].rho[i] - out[1].rho[i], 2);
  }
  ASSERT_GT(nv, 0.0);
  dv = std::sqrt(dv2 / nv);
  // In float the slow Poiseuille start-up leaves every density at rho0: then the other run must too.
  drho = nr > 0 ? std::sqrt(dr2 / nr) : (dr2 > 0 ? INFINITY : 0.0);
}

}  // namespace

class TermSets : public OnBackend {};

TEST_P(TermSets, FixedSetsGiveTheGenericSums) {
  const CaseRun runs[] = {
      // 0.1 s of the collapse (CFL 0.16; free fall from 2 m reaches 6.3 m/s)
      {source_root() / "bench" / "dambreak2d", {"particles.dp=0.04", "time.dt=1e-4"}, 1000, 6.3, TermSet::free_surface},
      {source_root() / "tutorials" / "poiseuille",
       {"particles.dp=5e-5", "time.dt=1.5e-5"},
       300,
       1e-4,
       TermSet::viscous},
  };
  // The same operations in the same order on the CPU: equal to round-off. The GPU build (fast math) may
  // contract and round them differently in the two sweeps; a term left out or added moves v and rho by
  // 1e-2 or more of their norm.
  const double tol = device() == "cpu" ? 1e-13 : 1e-5;
  for (const CaseRun& run : runs) {
    double dv = 0, drho = 0;
    difference(run, device(), dv, drho);
    std::printf(
        "    %s: fixed set vs generic sweep after %d steps, relative L2 difference of v %.2e, of rho - rho0 %.2e\n",
        run.dir.filename().c_str(), run.steps, dv, drho);
    EXPECT_LE(dv, tol) << run.dir;
    EXPECT_LE(drho, tol) << run.dir;
  }
}
POROSPH_ALL_BACKENDS(TermSets);

// A case takes a fixed set only when every switch matches; otherwise the most general sweep it needs.
TEST(TermSetOf, EverySwitchMustMatch) {
  const CaseConfig cfg = read_case(source_root() / "bench" / "dambreak2d", {});
  const auto set_of = [&](auto change) {
    PhysicsSetup ph = cfg.physics;
    change(ph);
    return term_set_of(make_sph_params<2, double>(ph));
  };
  EXPECT_EQ(set_of([](PhysicsSetup&) {}), TermSet::free_surface);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.xsph_eps = 0.5; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.laminar = true; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.density_diffusion = DensityDiffusion::none; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.pressure_form = PressureForm::colagrossi; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.continuity_form = ContinuityForm::colagrossi; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.phases.push_back(p.phases[0]); }), TermSet::any);  // walls of two phases
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.shifting.coefficient = 0.5; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) {
              p.artificial_alpha = 0;
              p.density_diffusion = DensityDiffusion::none;
              p.laminar = true;
            }),
            TermSet::viscous);
  EXPECT_EQ(term_set_of(make_sph_params<2, double>(cfg.physics), false), TermSet::no_multiphase);
}
