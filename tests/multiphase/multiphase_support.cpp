#include "multiphase/multiphase_support.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace porosph::test {

size_t History::column(const std::string& name) const {
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  throw std::runtime_error("history.csv has no column " + name);
}

History read_history(const std::filesystem::path& out_dir) {
  std::ifstream in(out_dir / "history.csv");
  if (!in) throw std::runtime_error("no history.csv in " + out_dir.string());
  History h;
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) h.names.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    h.rows.push_back(row);
  }
  return h;
}

double max_phase_mass_drift(const std::filesystem::path& out_dir) {
  const History h = read_history(out_dir);
  double drift = 0;
  for (size_t k = 0; k < h.names.size(); ++k) {
    if (h.names[k].rfind("mass_", 0) != 0) continue;
    const double m0 = h.rows.front()[k];
    for (const auto& r : h.rows) drift = std::max(drift, std::abs(r[k] - m0) / m0);
  }
  return drift;
}

std::vector<size_t> phase_particles(const Frame& f, int phase) {
  const auto ph = f.column("phase");
  const auto fluid = f.fluid();
  std::vector<size_t> out;
  for (size_t i = 0; i < ph.size(); ++i)
    if (fluid[i] && static_cast<int>(ph[i]) == phase) out.push_back(i);
  return out;
}

}  // namespace porosph::test
