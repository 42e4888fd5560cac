#pragma once
// Warnings about geometry the particles cannot resolve: boundary pieces smaller than dp, and pore
// throats narrower than the kernel support 2h. Each names the place so the user can find it.
#include <string>
#include <vector>

#include "meshed_model.hpp"
#include "particle_sampler.hpp"

namespace porosph::meshing {

std::vector<std::string> check_geometry(const MeshedModel& m, const ParticleSample& s, const std::string& file);

}  // namespace porosph::meshing
