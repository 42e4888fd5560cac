#include "staged_directory.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph::foam {

namespace fs = std::filesystem;

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

StagedDirectory::StagedDirectory(fs::path target, bool overwrite) : target_(std::move(target)), overwrite_(overwrite) {
  if (fs::exists(target_) && !overwrite_)
    throw IoError(target_.string() + ": exists already (pass --overwrite to replace it)");
  const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  if (!fs::is_directory(parent)) throw IoError(parent.string() + ": no such directory");
  std::string hidden = ".";
  hidden += target_.filename().string();
  hidden += ".sphToFoam-";
  hidden += std::to_string(::getpid());
  staging_ = parent / hidden;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw IoError("cannot create '" + staging_.string() + "': " + ec.message());
}

StagedDirectory::~StagedDirectory() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::write(const fs::path& relative, const std::string& bytes) {
  const fs::path p = staging_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw IoError("cannot create '" + p.parent_path().string() + "': " + ec.message());
  write_file_atomically(p, [&](std::string& out) { out = bytes; });
}

void StagedDirectory::publish() {
  fs::path old;
  if (fs::exists(target_)) {
    // rename() cannot replace a non-empty directory: move the old one aside first.
    old = staging_;
    old += ".old";
    std::error_code ec;
    fs::remove_all(old, ec);
    if (::rename(target_.c_str(), old.c_str()) != 0)
      throw IoError("cannot move '" + target_.string() + "' aside: " + errno_text());
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string why = errno_text();
    if (!old.empty()) ::rename(old.c_str(), target_.c_str());
    throw IoError("cannot rename '" + staging_.string() + "' to '" + target_.string() + "': " + why);
  }
  published_ = true;
  if (!old.empty()) {
    std::error_code ec;
    fs::remove_all(old, ec);
  }
}

}  // namespace porosph::foam
