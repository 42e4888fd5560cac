#pragma once
// Line probes (case file [[output.line]]): species concentrations and density interpolated at evenly
// spaced points of a segment, one block of CSV rows per output time, for comparisons with references.
#include <cstddef>
#include <cstdio>
#include <filesystem>

#include "case/case_config.hpp"
#include "sph/particle_set.hpp"

namespace porosph {

class LineProbeWriter {
 public:
  static constexpr size_t kFresh = ~size_t(0);
  // resume_outputs != kFresh: keep the existing file's first resume_outputs blocks (a restarted run that
  // had written that many outputs), else start a new file.
  LineProbeWriter(const std::filesystem::path& path, const LineProbe& probe, const PhysicsSetup& setup,
                  size_t resume_outputs = kFresh);
  ~LineProbeWriter();
  LineProbeWriter(const LineProbeWriter&) = delete;
  LineProbeWriter& operator=(const LineProbeWriter&) = delete;

  // Appends the rows of time t (one per point: time, s, x, y[, z], support, density, C.<name>...).
  void write(const ParticleSet& ps, double t);

 private:
  std::filesystem::path path_;
  LineProbe probe_;
  PhysicsSetup setup_;
  std::FILE* f_ = nullptr;
};

}  // namespace porosph
