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
  // A restarted run: the entries its checkpoint recorded (rewrites the file, dropping later ones).
  void restore(const std::vector<std::pair<double, std::string>>& entries);
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
  void write() const;
};

}  // namespace porosph
