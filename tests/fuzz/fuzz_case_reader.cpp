// libFuzzer target: any bytes as case.toml must give a valid case or a CaseError/IoError, never a crash,
// a hang, or another exception.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "case/case_config.hpp"
#include "case/particle_builder.hpp"
#include "io/io_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("porosph-fuzz-case-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  { std::ofstream(dir / "case.toml", std::ios::binary).write(reinterpret_cast<const char*>(data), size); }
  try {
    const porosph::CaseConfig c = porosph::read_case(dir);
    // Building particles is part of reading a case; keep fuzzed cases small enough to build.
    double cells = 1;
    for (int d = 0; d < c.physics.dim; ++d) cells *= (c.physics.domain_max[d] - c.physics.domain_min[d]) / c.physics.dp;
    if (cells < 2e5) porosph::build_particles(c);
  } catch (const porosph::CaseError&) {
  } catch (const porosph::IoError&) {
  }
  return 0;
}
