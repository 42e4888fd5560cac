#include "support/test_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <regex>

#include "backends/backend.hpp"

namespace porosph::test {

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("porosph-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}
TempDir::~TempDir() {
  std::error_code ec;
  if (!std::getenv("POROSPH_KEEP_TEST_DIRS")) std::filesystem::remove_all(path_, ec);
}
std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const auto p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

// POROSPH_SOURCE_DIR in the environment wins: test binaries built on one machine and run on another.
std::filesystem::path source_root() {
  const char* env = std::getenv("POROSPH_SOURCE_DIR");
  return std::filesystem::path(env && *env ? env : POROSPH_SOURCE_DIR);
}

std::vector<double> Frame::column(const std::string& array, int component) const {
  const VtuArray* a = data.find(array);
  if (!a) throw std::runtime_error("no array " + array);
  const auto all = a->as_double();
  std::vector<double> out(a->tuples());
  for (size_t i = 0; i < out.size(); ++i) out[i] = all[i * a->components + component];
  return out;
}
std::vector<double> Frame::coord(int d) const {
  std::vector<double> out(data.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = data.points[3 * i + d];
  return out;
}
std::vector<bool> Frame::fluid() const {
  const auto k = column("kind");
  std::vector<bool> out(k.size());
  for (size_t i = 0; i < k.size(); ++i) out[i] = k[i] == 0;
  return out;
}

std::vector<Frame> read_series(const std::filesystem::path& out_dir) {
  std::ifstream in(out_dir / "series.pvd");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<Frame> frames;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it)
    frames.push_back(Frame{std::stod((*it)[1]), read_vtu(out_dir / (*it)[2].str())});
  return frames;
}

RunSummary run_quietly(const std::filesystem::path& case_path, const std::vector<std::string>& overrides,
                       const std::filesystem::path& out_dir, const std::string& device, int threads) {
  const CaseConfig cfg = read_case(case_path, overrides);
  RunOptions opt;
  opt.device = device;
  opt.threads = threads;
  opt.output_dir = out_dir;
  opt.quiet = true;
  return run_case(cfg, opt);
}

std::map<std::string, std::vector<double>> read_history(const std::filesystem::path& out_dir) {
  std::ifstream in(out_dir / "history.csv");
  if (!in) throw std::runtime_error("no history.csv in " + out_dir.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (size_t at = 0; at <= line.size();) {
    const size_t comma = std::min(line.find(',', at), line.size());
    names.push_back(line.substr(at, comma - at));
    at = comma + 1;
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    size_t at = 0;
    for (const auto& n : names) {
      size_t used = 0;
      cols[n].push_back(std::stod(line.substr(at), &used));
      at += used + 1;
    }
  }
  return cols;
}

bool device_usable(const std::string& device) {
  if (device == "cpu" || device == "cpu-float") return true;
  return cuda_device_available();
}

}  // namespace porosph::test
