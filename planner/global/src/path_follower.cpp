#include "socnav/planner/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace socnav::planner {
namespace {

// Farther than this from the nearest path point, the robot is off its path.
constexpr double kOffPathM = 0.10;
// The least distance to the point the base steers for: nearer, its direction is noise, and a base
// standing on it turned in place for minutes (Willow Garage map, a path grazing the inflation).
constexpr double kMinAimM = 0.10;

}  // namespace

FollowerCommand PathFollower::follow(const SmoothPath& path, const ObstacleMap& map, double x,
                                     double y, double yaw, const FollowerOptions& o,
                                     const FollowerTarget& goal) {
  FollowerCommand cmd;
  const auto& pts = path.points;
  if (pts.empty()) {
    cmd.arrived = true;
    return cmd;
  }
  // Progress: the nearest point within the search window ahead of the last one.
  const std::size_t end = std::min(pts.size(), progress_ + o.search_window);
  double best = std::hypot(pts[progress_].x_m - x, pts[progress_].y_m - y);
  for (std::size_t k = progress_ + 1; k < end; ++k) {
    const double d = std::hypot(pts[k].x_m - x, pts[k].y_m - y);
    if (d < best) {
      best = d;
      progress_ = k;
    }
  }
  const PathPoint& last = pts.back();
  const double to_end = std::hypot(last.x_m - x, last.y_m - y);
  if (to_end <= o.goal_tolerance_m && progress_ + o.search_window >= pts.size()) {
    cmd.arrived = true;
    return cmd;
  }
  // The look-ahead point: lookahead_m further along the path, or its end.
  std::size_t target = progress_;
  while (target + 1 < pts.size() && pts[target].s_m < pts[progress_].s_m + o.lookahead_m) {
    ++target;
  }
  // Off the path (a side-step, or pushed off it), the way back must also keep the base's
  // clearance from the walls: the inflated map alone does not on a coarse map.
  const bool off_path = goal.lateral_offset_m != 0.0 || best > kOffPathM;
  const auto clear_to = [&](std::size_t k) {
    return map.segment_clear(x, y, pts[k].x_m, pts[k].y_m) &&
           (!off_path ||
            map.segment_keeps_clear(x, y, pts[k].x_m, pts[k].y_m, o.offset_clearance_m));
  };
  // A base whose centre is a few centimetres inside the inflation (beside a path that grazes it)
  // has no clear line to anywhere; it follows the path, which was planned clear.
  if (!map.blocked_at(x, y)) {
    while (target > progress_ && !clear_to(target)) --target;
  }
  while (target + 1 < pts.size() &&
         std::hypot(pts[target].x_m - x, pts[target].y_m - y) < kMinAimM) {
    ++target;
  }
  double tx = pts[target].x_m, ty = pts[target].y_m;
  if (goal.lateral_offset_m != 0.0) {
    // Back onto the path over the last metre: the goal is on it.
    const double offset = goal.lateral_offset_m * std::clamp(last.s_m - pts[target].s_m, 0.0, 1.0);
    const double ox = tx - offset * std::sin(pts[target].heading_rad);
    const double oy = ty + offset * std::cos(pts[target].heading_rad);
    if (map.segment_keeps_clear(x, y, ox, oy, o.offset_clearance_m)) {
      tx = ox;
      ty = oy;
    }
  }
  const double dx = tx - x;
  const double dy = ty - y;
  const double error = std::remainder(std::atan2(dy, dx) - yaw, 2.0 * std::numbers::pi);
  if (std::abs(error) > o.turn_in_place_rad) {
    cmd.w_radps = std::clamp(o.turn_gain * error, -o.max_yaw_rate_radps, o.max_yaw_rate_radps);
    return cmd;
  }
  // Pure pursuit: the arc through the look-ahead point has curvature 2 sin(error) / distance.
  const double distance = std::max(std::hypot(dx, dy), 1e-6);
  const double curvature = 2.0 * std::sin(error) / distance;
  double v = std::clamp(goal.speed_scale, 0.0, 1.0) * o.max_speed_mps * std::cos(error);
  v = std::min(v, o.approach_gain * (last.s_m - pts[progress_].s_m + to_end));
  v = std::max(v, 0.0);
  double w = v * curvature;
  if (std::abs(w) > o.max_yaw_rate_radps) {
    // Keep the arc: slow down rather than leave it.
    v *= o.max_yaw_rate_radps / std::abs(w);
    w = std::copysign(o.max_yaw_rate_radps, w);
  }
  cmd.v_mps = v;
  cmd.w_radps = w;
  return cmd;
}

}  // namespace socnav::planner
