#pragma once
// Hydrostatic initial densities ([physics] hydrostatic_start): a fluid at rest under gravity starts in
// equilibrium instead of collapsing onto its EOS and ringing.
#include "sph/particle_set.hpp"
#include "sph/physics_setup.hpp"

namespace porosph {

// Gravity must lie along one axis. The fluid particles are grouped in columns along it (bins of dp
// across); in each column, from the top down, p_i = sum over the particles above of rho0 |g| dp plus
// half of i's own, and rho_i = EOS_i^-1(p_i + background). Gaps in a column (a free surface, a bubble of
// vacuum) add nothing; a solid overhang is not seen (the fluid under it starts as if it were open).
void apply_hydrostatic_start(ParticleSet& ps, const PhysicsSetup& s);

}  // namespace porosph
