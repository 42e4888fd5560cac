#include "staged_directory.hpp"

#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph::meshing {

StagedDirectory::StagedDirectory(const std::filesystem::path& dir) : dir_(dir) {
  ensure_writable_directory(dir_);
  staging_ = dir_ / (".porosph-mesh-staging-" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
  std::filesystem::create_directory(staging_, ec);
  if (ec) throw IoError("cannot create '" + staging_.string() + "': " + ec.message());
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

std::filesystem::path StagedDirectory::file(const std::string& name) {
  names_.push_back(name);
  return staging_ / name;
}

void StagedDirectory::commit() {
  for (const auto& n : names_) {
    std::error_code ec;
    std::filesystem::rename(staging_ / n, dir_ / n, ec);
    if (ec)
      throw IoError("cannot move '" + (staging_ / n).string() + "' to '" + (dir_ / n).string() + "': " + ec.message());
  }
  names_.clear();
}

}  // namespace porosph::meshing
