#pragma once
// A periodic wake-up on CLOCK_MONOTONIC with absolute deadlines: a late period does not shift
// the ones after it (no drift), which is what a real-time loop (host, sim, HAL, emulator on the
// wall clock) needs. Start() takes "now" as the zero of the schedule.

#include <time.h>

#include <cmath>

namespace skate {

class PeriodicTimer {
 public:
  explicit PeriodicTimer(double period_s) : period_ns_(std::lround(period_s * 1e9)) { Start(); }
  void Start() { clock_gettime(CLOCK_MONOTONIC, &next_); }
  // Sleeps until the next deadline (returns at once when it has passed).
  void Wait() {
    next_.tv_nsec += period_ns_;
    while (next_.tv_nsec >= 1000000000L) {
      next_.tv_nsec -= 1000000000L;
      ++next_.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
  }

 private:
  long period_ns_;
  timespec next_{};
};

}  // namespace skate
