#pragma once
// Checkpoint files: the run's position in time plus the backend's complete state, version-tagged and
// checksummed. Writing keeps the previous checkpoint (checkpoint.prev.bin) until the new one is on disk
// whole; reading refuses a truncated or altered file with a message naming it.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sph/stepper_state.hpp"

namespace porosph {

struct RunState {
  double time = 0;
  uint64_t step = 0;
  int32_t frame = 0;      // outputs written so far
  uint32_t next_out = 0;  // index into the output schedule
  double dt_first = 0;
  std::vector<std::pair<double, std::string>> outputs;  // (time, file) of the .pvd so far
};

struct Checkpoint {
  std::string case_name, device;
  RunState run;
  StepperState state;
};

constexpr uint32_t kCheckpointVersion = 1;

// Writes dir/checkpoint.bin atomically; an existing one becomes dir/checkpoint.prev.bin first.
void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& c);
Checkpoint read_checkpoint(const std::filesystem::path& file);  // IoError naming the file on any problem

inline std::filesystem::path checkpoint_path(const std::filesystem::path& dir) { return dir / "checkpoint.bin"; }
inline std::filesystem::path previous_checkpoint_path(const std::filesystem::path& dir) {
  return dir / "checkpoint.prev.bin";
}

}  // namespace porosph
