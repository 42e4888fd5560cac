#pragma once
// Writes a file so that readers only ever see the old or the complete new version: temporary file in
// the same directory, flushed to disk, then renamed over the target.
#include <filesystem>
#include <functional>
#include <string>

namespace porosph {

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::string& bytes)>& fill);

// Creates the directory if needed and checks that a file can be written there.
void ensure_writable_directory(const std::filesystem::path& dir);

}  // namespace porosph
