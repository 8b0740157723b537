#pragma once
// What a stage sees while it runs, and the interface every stage implements.
#include <cstdint>

#include "socnav/hal/clock.hpp"

namespace socnav::firmware {

struct CycleContext {
  std::uint64_t cycle = 0;
  hal::TimeNs world_now_ns = 0;  // the robot's clock: monotonic on the robot, virtual in sim
  hal::TimeNs start_ns = 0;      // when the cycle started, on the timing clock
  hal::TimeNs deadline_ns = 0;   // when it must be finished, on the timing clock
  const hal::Clock* timing_clock = nullptr;

  // What is left of the cycle (ArduPilot's time_available_usec): the anytime planner's budget.
  std::int64_t time_available_us() const {
    return (deadline_ns - timing_clock->now_ns()) / hal::kNsPerUs;
  }
};

class StageHook {
 public:
  virtual ~StageHook() = default;
  virtual void run(const CycleContext& ctx) = 0;
};

}  // namespace socnav::firmware
