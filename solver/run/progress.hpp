#pragma once
// Progress report: a live line on a terminal, a summary line now and then otherwise (logs, CI).
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace porosph {

class Progress {
 public:
  Progress(double end_time, bool quiet);
  void update(double t, uint64_t step, double dt, size_t particles, bool force = false);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double end_;
  bool quiet_, tty_;
  Clock::time_point start_, last_;
  uint64_t last_step_ = 0;
  double next_fraction_ = 0.1;
  bool live_line_ = false;
};

}  // namespace porosph
