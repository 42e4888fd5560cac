#include "multiphase/multiphase_support.hpp"

#include <algorithm>
#include <cmath>

namespace porosph::test {

double max_phase_mass_drift(const std::filesystem::path& out_dir) {
  double drift = 0;
  for (const auto& [name, mass] : read_history(out_dir)) {
    if (name.rfind("mass_", 0) != 0) continue;
    for (double m : mass) drift = std::max(drift, std::abs(m - mass.front()) / mass.front());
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
