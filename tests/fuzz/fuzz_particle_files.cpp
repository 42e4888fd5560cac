// libFuzzer target: any bytes as a .vtu or .csv particle file, and as a checkpoint, must be read or
// refused with an IoError, never crash or throw anything else.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/checkpoint.hpp"
#include "io/io_error.hpp"
#include "io/particle_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("porosph-fuzz-files-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  for (const char* name : {"p.vtu", "p.csv", "checkpoint.bin"}) {
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
    try {
      if (std::string(name) == "checkpoint.bin")
        porosph::read_checkpoint(path);
      else
        porosph::read_particle_file(path);
    } catch (const porosph::IoError&) {
    }
  }
  return 0;
}
