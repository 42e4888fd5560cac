#pragma once
// SIGINT and SIGTERM, while an object of this class lives, only set a flag that the time loop polls: the
// run then writes a checkpoint and stops cleanly. A second signal of the same kind acts as usual.
#include <csignal>

namespace porosph {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int received() const;  // the signal number, or 0

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace porosph
