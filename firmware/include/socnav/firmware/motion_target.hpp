#pragma once
// What the planning stages ask the control stage for. Only a target written this cycle counts:
// a planner that did not run (skipped, failed, no path) leaves the robot holding still.
#include <cstdint>

namespace socnav::firmware {

enum class MotionMode : std::uint8_t {
  kHold,        // stay (the paper's Wait)
  kFollowPath,  // go along the smoothed global path (the paper's Go)
  kGiveWay,     // step off an unaware walker's way, without turning (planner/give_way.hpp)
};

struct MotionTarget {
  MotionMode mode = MotionMode::kHold;
  // kFollowPath: the share of full speed (Slow: one half) and the offset to the path's left (a
  // side-step), as the continuous social model chose; 1 and 0 on the grid model.
  double speed_scale = 1.0;
  double lateral_offset_m = 0.0;
  std::uint64_t cycle = 0;  // the cycle that wrote it
  bool written = false;
  // kGiveWay: the step's velocity in the map's frame.
  double step_vx_mps = 0.0, step_vy_mps = 0.0;
};

}  // namespace socnav::firmware
