// The pressure of every fluid particle, in lane 3 of its velocity slot, is its EOS pressure at every
// point where the wall pass and the sweeps may read it (sph/fluid_pressure.hpp): after an upload, after
// each step of either integrator (density updates, the miscible update), and after a restore from a
// checkpoint whose pressures are stale. A pressure one step old differs from the EOS by about
// 7 B |d rho| / rho0: up to 7.5e-5 B in the dam break's first 45 Verlet steps below, where the pressures
// of the stop before lagged by one step, far above the tolerance.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "backends/backend.hpp"
#include "case/particle_builder.hpp"
#include "sph/make_params.hpp"
#include "validation/backend_param.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

// The state array called name (const or not, as the state), or nullptr.
template <class State>
auto find_array(State& st, const std::string& name) -> decltype(&st.arrays.front()) {
  for (auto& a : st.arrays)
    if (a.name == name) return &a;
  return nullptr;
}

const StateArray& array(const StepperState& st, const std::string& name) {
  if (const StateArray* a = find_array(st, name)) return *a;
  throw std::runtime_error("no state array " + name);
}

// The real (float or double: real_size bytes) at byte offset `at` of a state array.
double real_at(const StateArray& a, size_t at, size_t real_size) {
  if (real_size == sizeof(float)) {
    float v;
    std::memcpy(&v, a.bytes.data() + at, sizeof v);
    return v;
  }
  double v;
  std::memcpy(&v, a.bytes.data() + at, sizeof v);
  return v;
}

// Lane k of slot i of an array of 4-lane slots.
double lane(const StateArray& a, uint32_t i, int k) {
  const size_t real_size = a.element_size / 4;
  return real_at(a, size_t(i) * a.element_size + k * real_size, real_size);
}

double scalar(const StateArray& a, uint32_t i) { return real_at(a, size_t(i) * a.element_size, a.element_size); }

// The largest |p_i - EOS(rho_i)| / B over the fluid particles of a saved state (EOS about m_i/V0_i where
// a species is miscible), and how many fluid particles there are.
double worst_pressure_error(const StepperState& st, const PhysicsSetup& physics, uint32_t& fluid) {
  const auto s = make_sph_params<2, double>(physics);
  const StateArray &xr = array(st, "position_density"), &vp = array(st, "velocity_pressure"), &tag = array(st, "tag"),
                   &mass = array(st, "mass");
  const StateArray* ref_volume = find_array(st, "ref_volume");
  double worst = 0;
  fluid = 0;
  for (uint32_t i = 0; i < st.n; ++i) {
    uint32_t t;
    std::memcpy(&t, tag.bytes.data() + size_t(i) * sizeof t, sizeof t);
    if (!Tag::is_fluid(t)) continue;
    ++fluid;
    const TaitEos<double>& eos = s.phase[Tag::phase(t)].eos;
    const double rho = lane(xr, i, 3);
    const double p = ref_volume ? eos.pressure(rho, scalar(mass, i) / scalar(*ref_volume, i)) : eos.pressure(rho);
    worst = std::max(worst, std::abs(lane(vp, i, 3) - p) / eos.B);
  }
  return worst;
}

struct LaneCase {
  std::filesystem::path dir;
  std::vector<std::string> overrides;
  int steps;
};

}  // namespace

class PressureLane : public OnBackend {};

TEST_P(PressureLane, HoldsTheEosPressureOfEveryFluidParticle) {
  const LaneCase cases[] = {
      // 45 steps: the Verlet run passes an Euler step (every 40th)
      {source_root() / "bench" / "dambreak2d", {"particles.dp=0.04", "time.dt=1e-4"}, 45},
      {source_root() / "bench" / "dambreak2d",
       {"particles.dp=0.04", "time.dt=1e-4", "time.integrator=\"symplectic\""},
       45},
      {source_root() / "tutorials" / "miscible-mixing", {"particles.dp=0.02", "time.dt=1e-3"}, 20},
  };
  // float stores p and rho with 24-bit mantissas, and (rho/rho0)^7 rounds 7 times: 1e-5 B leaves 10x room
  const double tol = device() == "cpu" ? 1e-12 : 1e-5;
  for (const LaneCase& c : cases) {
    const CaseConfig cfg = read_case(c.dir, c.overrides);
    auto be = make_backend(cfg.physics, BackendOptions{device(), 2, 0});
    be->upload(build_particles(cfg));
    uint32_t fluid = 0;
    EXPECT_LE(worst_pressure_error(be->save_state(), cfg.physics, fluid), tol) << c.dir << ": after the upload";
    ASSERT_GT(fluid, 0u);
    double worst = 0;
    for (int s = 0; s < c.steps; ++s) {
      be->step(cfg.time.dt_fixed);
      worst = std::max(worst, worst_pressure_error(be->save_state(), cfg.physics, fluid));
    }
    std::printf("    %s %s: largest |p - EOS(rho)| / B over %u fluid particles and %d steps %.2e\n",
                c.dir.filename().c_str(), c.overrides.back().c_str(), fluid, c.steps, worst);
    EXPECT_LE(worst, tol) << c.dir;

    // A checkpoint whose pressures are stale (as an older version wrote them): restored, they are the EOS's.
    StepperState st = be->save_state();
    StateArray* vp = find_array(st, "velocity_pressure");
    ASSERT_NE(vp, nullptr);
    for (uint32_t i = 0; i < st.n; ++i) {
      unsigned char* w = vp->bytes.data() + size_t(i) * vp->element_size + 3 * (vp->element_size / 4);
      std::memset(w, 0, vp->element_size / 4);  // 0.0 in either precision; walls are rewritten by the step
    }
    be->restore_state(st);
    EXPECT_LE(worst_pressure_error(be->save_state(), cfg.physics, fluid), tol) << c.dir << ": after a restore";
  }
}

POROSPH_ALL_BACKENDS(PressureLane);
