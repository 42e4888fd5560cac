#include "support/fixed_steps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "case/particle_builder.hpp"

namespace porosph::test {

FixedSteps run_fixed_steps(const CaseConfig& cfg, const ParticleSet& start, const BackendOptions& opt, int steps) {
  auto be = make_backend(cfg.physics, opt);
  be->upload(start);
  const double m0 = be->totals().mass[0];
  for (int s = 0; s < steps; ++s) {
    const StepStats st = be->step(cfg.time.dt_fixed);
    EXPECT_EQ(st.non_finite + st.lost, 0u) << opt.device << ", step " << s;
  }
  FixedSteps r;
  r.sorts = be->sorts();
  r.mass_drift = std::abs(be->totals().mass[0] - m0) / m0;
  be->download(r.end);
  return r;
}

FixedSteps run_fixed_steps(const std::filesystem::path& dir, const std::vector<std::string>& overrides,
                           const BackendOptions& opt, int steps) {
  const CaseConfig cfg = read_case(dir, overrides);
  return run_fixed_steps(cfg, build_particles(cfg), opt, steps);
}

FluidDifference fluid_difference(const ParticleSet& a, const ParticleSet& b, int dim) {
  FluidDifference diff;
  double num = 0, den = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!Tag::is_fluid(a.tag[i])) continue;
    for (int d = 0; d < dim; ++d) {
      const double va = a.vel[d][i], vb = b.vel[d][i];
      num += (va - vb) * (va - vb);
      den += va * va;
      diff.position = std::max(diff.position, std::abs(a.pos[d][i] - b.pos[d][i]));
    }
  }
  diff.velocity = std::sqrt(num / den);
  return diff;
}

}  // namespace porosph::test
