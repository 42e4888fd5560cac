#pragma once
// A directory that appears complete or not at all: files are written into a hidden sibling
// (".NAME.sphToFoam-PID") and the sibling is renamed onto NAME at the end. If anything fails before
// publish(), the sibling is removed and NAME is left as it was (absent, or the old directory).
#include <filesystem>
#include <string>

namespace porosph::foam {

class StagedDirectory {
 public:
  // IoError if target exists and overwrite is false, or the parent is not writable.
  StagedDirectory(std::filesystem::path target, bool overwrite);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  void write(const std::filesystem::path& relative, const std::string& bytes);
  // Moves the staged directory onto the target (replacing an old one when overwriting).
  void publish();

  const std::filesystem::path& staging() const { return staging_; }

 private:
  std::filesystem::path target_, staging_;
  bool overwrite_, published_ = false;
};

}  // namespace porosph::foam
