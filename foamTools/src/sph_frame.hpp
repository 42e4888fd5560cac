#pragma once
// One SPH output time: a particles_NNNN.vtu given directly, or picked by time from a series.pvd (an
// output directory or the .pvd itself).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/vtu.hpp"

namespace porosph::foam {

struct SphFrame {
  std::filesystem::path file;  // the .vtu read
  double time = 0;
  long index = 0;  // position in the series (0 for a lone .vtu)
  VtuData data;
};

// (time, file relative to the .pvd's folder) in file order; IoError naming the .pvd when unreadable.
std::vector<std::pair<double, std::string>> read_pvd(const std::filesystem::path& pvd);

// time: the output time wanted (a series must hold it to 1e-9 relative); none: the latest output.
// A lone .vtu takes its time from the series.pvd beside it, else `time` must be given.
SphFrame load_sph_frame(const std::filesystem::path& source, std::optional<double> time);

}  // namespace porosph::foam
