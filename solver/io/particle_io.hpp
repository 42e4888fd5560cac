#pragma once
// Particles <-> files: the output VTU of a state, and the particle files a case may load.
#include <filesystem>

#include "io/vtu.hpp"
#include "sph/particle_set.hpp"
#include "sph/physics_setup.hpp"

namespace porosph {

// Output fields: velocity, density, pressure, mass, phase, kind, group, id (vectors padded to 3), and
// C.<name> for every species [kg/m^3].
VtuData particles_to_vtu(const ParticleSet& ps, const PhysicsSetup& setup);

// Positions and optional arrays of a particle file: .vtu (any PoroSPH or meshing output) or .csv with a
// header naming columns x, y[, z][, vx, vy[, vz]].
VtuData read_particle_file(const std::filesystem::path& path);

}  // namespace porosph
