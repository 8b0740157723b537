#pragma once
// The path-following controller: pure pursuit (Coulter 1992) on the smoothed path, turning on the
// spot when the path lies far to the side, and slowing down before the end of the path. The
// look-ahead point is pulled back along the path until the straight line to it is clear on the
// inflated map, so the pursuit arc cannot cut a corner into an obstacle.
#include <cstddef>

#include "socnav/hal/hsr.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {

struct FollowerOptions {
  double lookahead_m = 0.6;
  double max_speed_mps = hal::hsr::kMaxSpeedMps;
  double max_yaw_rate_radps = hal::hsr::kMaxYawRateRadps;
  double goal_tolerance_m = 0.10;
  double turn_in_place_rad = 1.0;     // heading error beyond which the robot turns without driving
  double turn_gain = 2.0;             // yaw rate per radian of heading error when turning in place
  double approach_gain = 0.8;         // speed per metre left near the end (1/s)
  std::size_t search_window = 200;    // path points ahead searched for the robot's progress
  double offset_clearance_m = 0.265;  // kept from walls off the path: the base's radius and 5 cm
};

// What the local planner asks of the follower beyond the path: a share of the full speed (Slow)
// and a lateral offset to the path's left (a side-step of the continuous social model).
struct FollowerTarget {
  double speed_scale = 1.0;
  double lateral_offset_m = 0.0;
};

struct FollowerCommand {
  double v_mps = 0.0;
  double w_radps = 0.0;
  bool arrived = false;
};

class PathFollower {
 public:
  void reset() { progress_ = 0; }
  // The pursuit point is moved `target.lateral_offset_m` to the path's left when the way to it is
  // clear, else it stays on the path.
  FollowerCommand follow(const SmoothPath& path, const ObstacleMap& map, double x_m, double y_m,
                         double yaw_rad, const FollowerOptions& options,
                         const FollowerTarget& target = {});
  // Index of the path point nearest the robot (never moves backwards).
  std::size_t progress() const { return progress_; }

 private:
  std::size_t progress_ = 0;
};

}  // namespace socnav::planner
