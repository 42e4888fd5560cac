#pragma once
// The run driver: builds particles, picks the backend, advances in time, writes outputs.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "case/case_config.hpp"

namespace porosph {

struct RunOptions {
  std::string device;                // empty: the case's choice
  int threads = -1;                  // -1: the case's choice
  std::filesystem::path output_dir;  // empty: the case's choice
  bool quiet = false;
  // Continue from a checkpoint: an empty path means <output>/checkpoint.bin.
  std::optional<std::filesystem::path> restart;
};

// The run stopped because the simulation went wrong (NaN, particles lost, dt collapse).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT or SIGTERM stopped the run after writing a checkpoint.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

struct RunSummary {
  uint64_t steps = 0;
  double time = 0, wall_seconds = 0;
  size_t particles = 0, fluid = 0, wall = 0;
  std::filesystem::path output_dir;
};

RunSummary run_case(const CaseConfig& config, const RunOptions& options);

}  // namespace porosph
