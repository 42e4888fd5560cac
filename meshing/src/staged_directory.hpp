#pragma once
// Files written into a hidden staging folder inside the output directory and moved into place only
// once all of them are complete: a run that fails leaves the directory as it was.
#include <filesystem>
#include <string>
#include <vector>

namespace porosph::meshing {

class StagedDirectory {
 public:
  explicit StagedDirectory(const std::filesystem::path& dir);  // IoError if dir cannot be written
  ~StagedDirectory();                                          // removes what was not committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where to write `name` now; it is moved to dir/name by commit().
  std::filesystem::path file(const std::string& name);
  void commit();  // IoError if a rename fails
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, staging_;
  std::vector<std::string> names_;
};

}  // namespace porosph::meshing
