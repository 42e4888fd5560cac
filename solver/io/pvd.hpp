#pragma once
// ParaView .pvd collection listing the VTU file of every output time; rewritten atomically after each
// output so that it always names complete files only.
#include <filesystem>
#include <string>
#include <vector>

namespace porosph {

class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path path) : path_(std::move(path)) {}
  void add(double time, const std::string& file_name);  // file_name relative to the .pvd's folder
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace porosph
