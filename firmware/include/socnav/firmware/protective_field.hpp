#pragma once
// The base's protective field, as a safety laser scanner has one: a rectangle ahead of the
// robot (ahead in the way it travels: a give-way step sideways turns the field with it), as wide as
// the base plus a side margin and as long as the stopping distance at the commanded speed plus a
// margin. A lidar return inside it stops forward motion for this cycle, whatever the planners
// decided: the social planner reasons on 0.75 m cells and tracks that lag the people by a cycle or
// two, and neither may drive the base into a leg. Returns that fall within `map_tolerance_m` of an
// obstacle of the map are its walls, which the global path already keeps clear of: they stop the
// base only within a field cut to its own width and stopping distance plus `wall_margin_m`. A
// path through cell centres (0.375 m from the walls) never meets that short field, but a base off
// its path (after a give-way step, or an Avoid) that the path follower steers back across a corner
// stops short of the wall instead of pushing into it. Turning on the spot stays allowed, so a
// robot that waits can still turn onto an Avoid path.
#include "socnav/hal/hsr.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/perception/laser_people.hpp"
#include "socnav/planner/obstacle_map.hpp"

namespace socnav::firmware {

struct ProtectiveFieldConfig {
  bool enabled = true;
  double robot_radius_m = hal::hsr::kBaseRadiusM;
  double front_margin_m = 0.25;  // free space kept ahead beyond the stopping distance
  double side_margin_m = 0.05;
  double decel_mps2 = 1.0;        // the base's braking, for the stopping distance
  double map_tolerance_m = 0.10;  // lidar noise and localisation error round the map's walls
  double wall_margin_m = 0.03;    // the walls' field: beyond the base and its stopping distance
};

// Whether a return of `scan` (taken by a lidar at `mount` on the base) lies in the field for a
// base at `pose` travelling at `v_mps` in the direction `travel_rad` of its own frame (0 ahead,
// pi/2 to its left). `nearest_m`, when given, gets the closest such return's distance ahead of
// the base's centre, along that direction.
bool protective_field_blocked(const hal::LidarScan& scan, const perception::Pose2& mount,
                              const perception::Pose2& pose, double v_mps, double travel_rad,
                              const planner::ObstacleMap& map, const ProtectiveFieldConfig& config,
                              double* nearest_m = nullptr);

}  // namespace socnav::firmware
