#pragma once
// Simulated time: advances only when the simulation steps, so a run goes as fast as the host
// allows and repeats exactly.
#include "socnav/hal/clock.hpp"

namespace socnav::hal::sim {

class VirtualClock final : public Clock {
 public:
  TimeNs now_ns() const override { return now_ns_; }
  void advance(TimeNs dt_ns) { now_ns_ += dt_ns; }
  void reset(TimeNs now_ns = 0) { now_ns_ = now_ns; }

 private:
  TimeNs now_ns_ = 0;
};

}  // namespace socnav::hal::sim
