#include "socnav/firmware/protective_field.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {

bool protective_field_blocked(const hal::LidarScan& scan, const perception::Pose2& mount,
                              const perception::Pose2& pose, double v_mps, double travel_rad,
                              const planner::ObstacleMap& map, const ProtectiveFieldConfig& config,
                              double* nearest_m) {
  if (!config.enabled) return false;
  const double speed = std::max(0.0, v_mps);
  const double stopping = speed * speed / (2.0 * config.decel_mps2);
  const double length = config.robot_radius_m + stopping + config.front_margin_m;
  const double half_width = config.robot_radius_m + config.side_margin_m;
  const double wall_length = config.robot_radius_m + stopping + config.wall_margin_m;
  const perception::Pose2 sensor = pose * mount;
  // The field's own frame: x along the travel, y to its left.
  const perception::Pose2 field{pose.x_m, pose.y_m, pose.yaw_rad + travel_rad};
  bool blocked = false;
  double nearest = length;
  for (std::uint32_t b = 0; b < scan.beam_count; ++b) {
    if (!scan.has_return(b)) continue;
    const double r = scan.ranges_m[b];
    const double a = scan.angle_rad(b);
    double wx = 0.0, wy = 0.0, ax = 0.0, ay = 0.0;
    sensor.to_world(r * std::cos(a), r * std::sin(a), wx, wy);
    field.to_local(wx, wy, ax, ay);  // ahead (x) and to the left (y) of the base's centre
    if (ax <= 0.0 || ax >= length || std::abs(ay) >= half_width) continue;
    if (map.obstacle_near(wx, wy, config.map_tolerance_m) &&
        (ax >= wall_length || std::abs(ay) >= config.robot_radius_m)) {
      continue;
    }
    blocked = true;
    nearest = std::min(nearest, ax);
  }
  if (nearest_m != nullptr) *nearest_m = nearest;
  return blocked;
}

}  // namespace socnav::firmware
