#pragma once
// Helpers of the multiphase tests: history.csv columns, per-phase sums over a frame.
#include <filesystem>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace porosph::test {

// Every row of history.csv as numbers, with the header's column names.
struct History {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string& name) const;
};
History read_history(const std::filesystem::path& out_dir);

// Largest relative change of each phase's mass over the run (history.csv, first row against every row).
double max_phase_mass_drift(const std::filesystem::path& out_dir);

// Fluid particles of one phase in a frame: their indices.
std::vector<size_t> phase_particles(const Frame& f, int phase);

}  // namespace porosph::test
