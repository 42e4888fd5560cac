#pragma once
// Turns a case's regions into particles: lattice points inside boxes and spheres, plus particle files.
#include "case/case_config.hpp"
#include "sph/particle_set.hpp"

namespace porosph {

// Rules: lattice regions take the points x = domain.min + (i + 1/2) dp inside them; a later fluid
// region replaces an earlier one where they overlap; walls replace fluid. File particles are added as
// they are. Throws CaseError when the case yields no fluid or a file cannot be used.
ParticleSet build_particles(const CaseConfig& c);

}  // namespace porosph
