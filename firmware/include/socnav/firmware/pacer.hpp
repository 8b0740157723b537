#pragma once
// Paces the loop on the real monotonic clock: sleeps (between cycles, never inside one) until the
// next period boundary. A cycle that ends past a boundary does not cause a burst of catch-up
// cycles: the schedule moves on to the next boundary, and the executive counts the slip.
#include "socnav/hal/clock.hpp"

namespace socnav::firmware {

class RealTimePacer {
 public:
  RealTimePacer(const hal::Clock& clock, hal::TimeNs period_ns)
      : clock_(clock), period_ns_(period_ns), next_start_ns_(clock.now_ns()) {}

  // Waits for the next cycle's start; returns the time it was scheduled for.
  hal::TimeNs wait_for_next_cycle() {
    const hal::TimeNs scheduled = next_start_ns_;
    if (clock_.now_ns() < scheduled) hal::sleep_until_monotonic_ns(scheduled);
    next_start_ns_ += period_ns_;
    const hal::TimeNs now = clock_.now_ns();
    if (now >= next_start_ns_) {
      // Already past the next boundary: skip to the one after now.
      next_start_ns_ += (now - next_start_ns_) / period_ns_ * period_ns_ + period_ns_;
    }
    return scheduled;
  }

 private:
  const hal::Clock& clock_;
  hal::TimeNs period_ns_;
  hal::TimeNs next_start_ns_;
};

}  // namespace socnav::firmware
