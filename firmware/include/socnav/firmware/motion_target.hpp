#pragma once
// What the planning stages ask the control stage for. Only a target written this cycle counts:
// a planner that did not run (skipped, failed, no path) leaves the robot holding still.
#include <cstdint>

namespace socnav::firmware {

enum class MotionMode : std::uint8_t {
  kHold,        // stay (the paper's Wait)
  kFollowPath,  // go along the smoothed global path (the paper's Go)
};

struct MotionTarget {
  MotionMode mode = MotionMode::kHold;
  std::uint64_t cycle = 0;  // the cycle that wrote it
  bool written = false;
  // Written back by the control stage: its protective field held the last Go. The plan stage
  // counts such cycles as waiting, so a robot held by someone standing close still reaches Avoid.
  bool held_by_field = false;
};

}  // namespace socnav::firmware
