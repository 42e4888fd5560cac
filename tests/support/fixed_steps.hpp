#pragma once
// A case advanced a fixed number of steps on one backend, in-process, and the difference of two such runs'
// fluid: what the tests comparing backends, loops or neighbour structures share.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "backends/backend.hpp"
#include "case/case_config.hpp"
#include "sph/particle_set.hpp"

namespace porosph::test {

struct FixedSteps {
  ParticleSet end;        // the state after the last step, in id order
  uint64_t sorts = 0;     // cell sorts made, counting the upload's
  double mass_drift = 0;  // relative change of phase 0's total mass
};

// `steps` steps of the case's fixed dt from `start`; a step that reports a non-finite or lost particle
// fails the calling test.
FixedSteps run_fixed_steps(const CaseConfig& cfg, const ParticleSet& start, const BackendOptions& opt, int steps);
// The same from the case directory with the overrides.
FixedSteps run_fixed_steps(const std::filesystem::path& dir, const std::vector<std::string>& overrides,
                           const BackendOptions& opt, int steps);

struct FluidDifference {
  double velocity = 0;  // relative L2 difference of the fluid particles' velocities (b against a)
  double position = 0;  // the largest difference of a fluid particle's coordinate
};
// Particle by particle (both sets in id order, as download gives them).
FluidDifference fluid_difference(const ParticleSet& a, const ParticleSet& b, int dim);

}  // namespace porosph::test
