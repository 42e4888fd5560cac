#include "run/progress.hpp"

#include <unistd.h>

namespace porosph {

Progress::Progress(double end_time, bool quiet)
    : end_(end_time), quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_(start_) {}

void Progress::update(double t, uint64_t step, double dt, size_t particles, bool force) {
  if (quiet_) return;
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double fraction = end_ > 0 ? t / end_ : 1.0;
  const bool due = tty_ ? since_last >= 0.5 : (fraction >= next_fraction_ || since_last >= 60.0);
  if (!due && !force) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = since_last > 0 ? (step - last_step_) / since_last : 0.0;
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0.0;
  if (tty_) {
    std::fprintf(stderr, "\r  t = %-11.5g step %-9llu dt = %-10.4g %7.1f steps/s  %5.1f%%  ETA %6.0f s   ", t,
                 static_cast<unsigned long long>(step), dt, rate, 100 * fraction, eta);
    live_line_ = true;
  } else {
    std::fprintf(stderr, "  t = %.6g  step %llu  dt = %.4g  %.1f steps/s  %.3g particle-steps/s  %.0f%%  ETA %.0f s\n",
                 t, static_cast<unsigned long long>(step), dt, rate, rate * particles, 100 * fraction, eta);
    while (next_fraction_ <= fraction) next_fraction_ += 0.1;
  }
  std::fflush(stderr);
  last_ = now;
  last_step_ = step;
}

void Progress::finish() {
  if (live_line_) std::fprintf(stderr, "\n");
  live_line_ = false;
}

}  // namespace porosph
