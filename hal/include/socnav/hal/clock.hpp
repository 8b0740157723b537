#pragma once
// Clocks. The executive measures stages with the real monotonic clock even when the world runs on
// a virtual one (hal/sim), so the timing report is honest in simulation too.
#include "socnav/hal/time.hpp"

namespace socnav::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimeNs now_ns() const = 0;
};

// CLOCK_MONOTONIC: never jumps, unaffected by NTP slews of wall time.
class MonotonicClock final : public Clock {
 public:
  TimeNs now_ns() const override;
};

// CPU time consumed by the calling thread. Compared with the monotonic clock it tells preemption
// (wall time grows, CPU time does not) apart from compute.
TimeNs thread_cpu_time_ns();

// Sleeps until an absolute time on the monotonic clock. Only the real-time pacer calls this,
// between cycles, never a stage.
void sleep_until_monotonic_ns(TimeNs deadline_ns);

}  // namespace socnav::hal
