#pragma once
// Helpers of the multiphase tests: per-phase mass drift from history.csv, per-phase particles of a frame.
#include <filesystem>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace porosph::test {

// Largest relative change of each phase's mass over the run (history.csv, first row against every row).
double max_phase_mass_drift(const std::filesystem::path& out_dir);

// Fluid particles of one phase in a frame: their indices.
std::vector<size_t> phase_particles(const Frame& f, int phase);

}  // namespace porosph::test
