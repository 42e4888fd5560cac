#pragma once
// Helpers shared by the tests: temporary case directories, running a case in-process, reading frames.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "case/case_config.hpp"
#include "io/vtu.hpp"
#include "run/simulation.hpp"

namespace porosph::test {

// A fresh directory under the system temp folder, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// The repository's root (tests read tutorial cases from it).
std::filesystem::path source_root();

struct Frame {
  double time;
  VtuData data;
  std::vector<double> column(const std::string& array, int component = 0) const;
  std::vector<double> coord(int d) const;
  std::vector<bool> fluid() const;
};

// Relative L2 error of array `name` of the fluid particles against exact(x), over those with keep(x).
template <class Exact, class Keep>
double fluid_error(const Frame& fr, const std::string& name, int axis, Exact exact, Keep keep) {
  const auto x = fr.coord(axis);
  const auto c = fr.column(name);
  const auto fluid = fr.fluid();
  double num = 0, den = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!fluid[i] || !keep(x[i])) continue;
    const double e = exact(x[i]);
    num += (c[i] - e) * (c[i] - e);
    den += e * e;
  }
  return std::sqrt(num / den);
}
// The same over every fluid particle.
template <class Exact>
double fluid_error(const Frame& fr, const std::string& name, int axis, Exact exact) {
  return fluid_error(fr, name, axis, exact, [](double) { return true; });
}

// All frames listed in out_dir/series.pvd, in order.
std::vector<Frame> read_series(const std::filesystem::path& out_dir);

// Runs a case (directory or case.toml) with overrides into out_dir on the given device, quietly.
RunSummary run_quietly(const std::filesystem::path& case_path, const std::vector<std::string>& overrides,
                       const std::filesystem::path& out_dir, const std::string& device, int threads = 2);

// The columns of out_dir/history.csv by name.
std::map<std::string, std::vector<double>> read_history(const std::filesystem::path& out_dir);

// Whether the backend can run on this machine (cuda needs a GPU).
bool device_usable(const std::string& device);

}  // namespace porosph::test
