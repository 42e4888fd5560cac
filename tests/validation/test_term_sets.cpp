// The fluid sweeps built for a fixed term set (sph/term_set.hpp) give the sums of the sweep that reads
// every switch from the case: a dam break (free surface), Poiseuille start-up (viscous), a water-air dam
// break and two layers sheared (multiphase) stepped with each, on each backend. And a case takes a fixed
// set only when every switch matches, and a set of one phase only when its particles have one mass.
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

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

// ||a - b|| / ||b - base|| over the fluid, of the velocity and of the density, base giving each
// particle's reference velocity and density (of b's particle i; a's i is the same particle).
template <class Base>
void relative_difference(const ParticleSet& a, const ParticleSet& b, Base base, double& dv, double& drho) {
  double nv = 0, dv2 = 0, nr = 0, dr2 = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    if (!Tag::is_fluid(b.tag[i])) continue;
    const auto [v0, rho0] = base(i);
    for (int d = 0; d < 2; ++d) {
      nv += std::pow(b.vel[d][i] - v0[d], 2);
      dv2 += std::pow(a.vel[d][i] - b.vel[d][i], 2);
    }
    nr += std::pow(b.rho[i] - rho0, 2);
    dr2 += std::pow(a.rho[i] - b.rho[i], 2);
  }
  ASSERT_GT(nv, 0.0);
  dv = std::sqrt(dv2 / nv);
  // In float the slow Poiseuille start-up leaves every density at rho0: then the other run must too.
  drho = nr > 0 ? std::sqrt(dr2 / nr) : (dr2 > 0 ? INFINITY : 0.0);
}

struct Differences {
  double run_v, run_rho;          // of v and rho - rho0 after the steps, each sweep from the start
  double probe_v, probe_rho;      // of the changes of v and rho in one probe step from the same state
  double control_v, control_rho;  // the probe's, the generic sweep's without its dissipation terms
};

// The control's physics: the dam break without its artificial viscosity and density diffusion,
// Poiseuille without its viscosity.
PhysicsSetup without_dissipation(PhysicsSetup p) {
  p.artificial_alpha = 0;
  p.density_diffusion = DensityDiffusion::none;
  p.laminar = false;
  return p;
}

std::unique_ptr<Backend> backend(const PhysicsSetup& physics, const std::string& device, bool generic) {
  BackendOptions opt{device, 2, 0};
  opt.generic_terms = generic;
  return make_backend(physics, opt);
}

// Each sweep steps the case from the start; then each takes one probe step from the generic sweep's final
// state. The probe step is 50 of the case's steps long, so that its changes of v and rho (linear in the
// rates under Verlet) stand far above the last bit of the stored v and rho: it compares the two sweeps'
// rates at a developed state, which the runs from the start cannot do in float, where a free surface
// amplifies a difference of round-off over the steps. The control is the probe step of the generic
// sweep without the dissipation terms, which the tolerance must tell apart.
Differences differences(const CaseRun& c, const std::string& device) {
  const CaseConfig cfg = read_case(c.dir, c.overrides);
  EXPECT_EQ(term_set_of(make_sph_params<2, double>(cfg.physics)), c.set);
  const ParticleSet ps = build_particles(cfg);
  ParticleSet out[2], probe[3];
  StepperState developed;
  for (int k = 0; k < 2; ++k) {
    auto be = backend(cfg.physics, device, k == 1);
    be->upload(ps);
    // the sweeps compared are the set's and the generic one
    EXPECT_EQ(be->term_set(), k == 0 ? c.set : term_set_of(make_sph_params<2, double>(cfg.physics), false));
    StepStats st;
    for (int s = 0; s < c.steps; ++s) st = be->step(cfg.time.dt_fixed);
    // a run that blew up would compare noise
    EXPECT_TRUE(std::isfinite(st.v_max2) && st.v_max2 < c.v_max * c.v_max) << c.dir << ": |v| " << std::sqrt(st.v_max2);
    be->download(out[k]);
    if (k == 1) developed = be->save_state();
  }
  const PhysicsSetup dropped = without_dissipation(cfg.physics);
  for (int k = 0; k < 3; ++k) {
    auto be = backend(k < 2 ? cfg.physics : dropped, device, k > 0);
    be->upload(ps);
    be->restore_state(developed);
    be->step(50 * cfg.time.dt_fixed);
    be->download(probe[k]);
  }
  Differences r{};
  relative_difference(
      out[0], out[1],
      [&](size_t i) {
        return std::pair{std::array<double, 2>{0, 0}, cfg.physics.phases.at(Tag::phase(out[1].tag[i])).rho0};
      },
      r.run_v, r.run_rho);
  const ParticleSet& s = out[1];
  const auto developed_state = [&](size_t i) {
    return std::pair{std::array<double, 2>{s.vel[0][i], s.vel[1][i]}, s.rho[i]};
  };
  relative_difference(probe[0], probe[1], developed_state, r.probe_v, r.probe_rho);
  relative_difference(probe[2], probe[1], developed_state, r.control_v, r.control_rho);
  return r;
}

}  // namespace

class TermSets : public OnBackend {};

TEST_P(TermSets, FixedSetsGiveTheGenericSums) {
  const CaseRun runs[] = {
      // 0.1 s of the collapse (CFL 0.16; free fall from 2 m reaches 6.3 m/s)
      {source_root() / "bench" / "dambreak2d", {"particles.dp=0.04", "time.dt=1e-4"}, 1000, 6.3, TermSet::free_surface},
      {source_root() / "bench" / "dambreak2d",
       {"particles.dp=0.04", "time.dt=1e-4", "physics.density_diffusion=\"fourtakas\""},
       1000,
       6.3,
       TermSet::free_surface_fourtakas},
      {source_root() / "tutorials" / "poiseuille",
       {"particles.dp=5e-5", "time.dt=1.5e-5"},
       300,
       1e-4,
       TermSet::viscous},
      // water and air (1000:1) with pairwise forces, shifting and artificial viscosity, walls of both phases:
      // 0.01 s of the collapse at CFL 0.23 in the air
      {source_root() / "tutorials" / "dambreak-two-phase",
       {"particles.dp=0.01", "time.dt=1e-5"},
       1000,
       1.0,
       TermSet::multiphase},
      // two layers of different density and viscosity, harmonic mean, driven by a pressure gradient
      {source_root() / "tutorials" / "two-layer-poiseuille",
       {"particles.dp=5e-5", "time.dt=2e-5"},
       300,
       1e-4,
       TermSet::multiphase},
  };
  // The same operations in the same order on the CPU: the same rates, and the same state after the steps
  // from the start. The GPU build (fast math) may contract and round them differently in the two sweeps:
  // rates equal to float round-off, but after 1000 steps of the dam break, whose free surface amplifies
  // round-off, v differs by 2.7e-5 and rho - rho0 by 2.8e-3 (H100), so only the CPU's runs are compared.
  const double tol = device() == "cpu" ? 1e-13 : 1e-5;
  for (const CaseRun& run : runs) {
    const Differences d = differences(run, device());
    std::printf(
        "    %s: fixed set vs generic sweep, relative L2 difference after %d steps of v %.2e, of rho - rho0 "
        "%.2e; of a probe step's changes of v %.2e, of rho %.2e (control without dissipation: %.2e, %.2e)\n",
        run.dir.filename().c_str(), run.steps, d.run_v, d.run_rho, d.probe_v, d.probe_rho, d.control_v, d.control_rho);
    EXPECT_LE(d.probe_v, tol) << run.dir;
    EXPECT_LE(d.probe_rho, tol) << run.dir;
    EXPECT_GT(d.control_v, 100 * tol) << run.dir;
    if (device() != "cuda") {
      EXPECT_LE(d.run_v, tol) << run.dir;
      EXPECT_LE(d.run_rho, tol) << run.dir;
    }
  }
}
POROSPH_ALL_BACKENDS(TermSets);

// A case takes a fixed set only when every switch matches, walls at rest included; otherwise the most
// general sweep it needs.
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
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.density_diffusion = DensityDiffusion::fourtakas; }),
            TermSet::free_surface_fourtakas);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.pressure_form = PressureForm::colagrossi; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.continuity_form = ContinuityForm::colagrossi; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.phases.push_back(p.phases[0]); }), TermSet::any);  // walls of two phases
  // a moving wall
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.groups.at(0).velocity[1] = 0.1; }), TermSet::no_multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.shifting.coefficient = 0.5; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) {
              p.artificial_alpha = 0;
              p.density_diffusion = DensityDiffusion::none;
              p.laminar = true;
            }),
            TermSet::viscous);
  EXPECT_EQ(term_set_of(make_sph_params<2, double>(cfg.physics), false), TermSet::no_multiphase);
}

// The multiphase set: Colagrossi's forms, laminar viscosity and walls at rest; artificial viscosity and
// the multiphase terms as the case has them, an adaptive h aside; particles of several masses.
TEST(TermSetOf, MultiphaseSwitchesMustMatch) {
  const CaseConfig cfg = read_case(source_root() / "tutorials" / "dambreak-two-phase", {});
  const auto set_of = [&](auto change, bool one_mass = false) {
    PhysicsSetup ph = cfg.physics;
    change(ph);
    return term_set_of(make_sph_params<2, double>(ph), true, one_mass);
  };
  EXPECT_EQ(set_of([](PhysicsSetup&) {}), TermSet::multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.artificial_alpha = 0; }), TermSet::multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.shifting.coefficient = 0; }), TermSet::multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.pairwise.on = false; }), TermSet::multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.viscosity_mean = ViscosityMean::harmonic; }), TermSet::multiphase);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.laminar = false; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.pressure_form = PressureForm::symmetric; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.continuity_form = ContinuityForm::standard; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.density_diffusion = DensityDiffusion::molteni; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.xsph_eps = 0.5; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.groups.at(0).velocity[0] = 0.1; }), TermSet::any);
  EXPECT_EQ(set_of([](PhysicsSetup& p) { p.mp.variable_h.on = true; }), TermSet::any);
  EXPECT_EQ(term_set_of(make_sph_params<2, double>(cfg.physics), false, false), TermSet::any);
  // one phase of one mass with Colagrossi's forms and laminar viscosity, and shifting: the multiphase set
  // too, where a set of one phase has none of these
  EXPECT_EQ(set_of(
                [](PhysicsSetup& p) {
                  p.phases.resize(1);
                  p.groups.resize(1);
                },
                true),
            TermSet::multiphase);
}

// The multiphase cases we ship run the multiphase set's sweeps, not the generic ones.
TEST(TermSetOf, ShippedMultiphaseCasesTakeTheMultiphaseSet) {
  for (const char* dir : {"bench/drainage3d", "tutorials/rising-bubble/hysing", "tutorials/rising-bubble/batchelor",
                          "tutorials/two-layer-poiseuille", "tutorials/dambreak-two-phase"}) {
    const CaseConfig cfg = read_case(source_root() / dir, {});
    const bool three_d = cfg.physics.dim == 3;
    const TermSet t = three_d ? term_set_of(make_sph_params<3, double>(cfg.physics), true, false)
                              : term_set_of(make_sph_params<2, double>(cfg.physics), true, false);
    EXPECT_EQ(t, TermSet::multiphase) << dir;
  }
}

// A fixed set reads one mass for every particle (ParticleView::mass0): particles of two masses, uploaded
// or restored from a checkpoint, run the generic sweep.
TEST(TermSetOf, OneMassForAllParticles) {
  const CaseConfig cfg = read_case(source_root() / "bench" / "dambreak2d", {"particles.dp=0.04"});
  const ParticleSet one = build_particles(cfg);
  ParticleSet two = one;
  two.mass[0] *= 1.5;
  auto be = backend(cfg.physics, "cpu", false);
  be->upload(one);
  EXPECT_EQ(be->term_set(), TermSet::free_surface);
  be->upload(two);
  EXPECT_EQ(be->term_set(), TermSet::no_multiphase);
  const StepperState st = be->save_state();
  be->upload(one);
  EXPECT_EQ(be->term_set(), TermSet::free_surface);
  be->restore_state(st);
  EXPECT_EQ(be->term_set(), TermSet::no_multiphase);
}
