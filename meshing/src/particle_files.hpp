#pragma once
// The particle files of a sample, as VTU that a case loads with [[fluid]]/[[wall]] file = "...":
//   fluid.vtu            fluid particles (array kind = 0)
//   wall_<group>.vtu     one per wall group (kind = 1, normal, wall_distance)
//   particles.vtu        everything together for viewing (kind, group: -1 fluid else the wall group's
//                        index in name order, normal, wall_distance)
#include <string>
#include <vector>

#include "particle_sampler.hpp"
#include "staged_directory.hpp"

namespace porosph::meshing {

// File name of a wall group's particles: wall_<name>.vtu, characters other than letters, digits, '-'
// and '_' replaced by '_'.
std::string wall_file_name(const std::string& group);

// Writes the files into `out` and returns their names, in the order written.
std::vector<std::string> write_particle_files(const ParticleSample& s, StagedDirectory& out);

}  // namespace porosph::meshing
