#pragma once
// A room for the localisation tests, drawn at 5 cm a pixel, and a lidar cast into it: the
// truth the localiser is judged against.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/planar_pose.hpp"

namespace socnav::planner::testing {

constexpr double kRoomPixelM = 0.05;

// A 12 m x 8 m room with a wall half across it, two pillars and two corner blocks: no two places in
// it look alike to a lidar, and no heading at a place looks like another.
inline std::unique_ptr<ObstacleMap> asymmetric_room() {
  const std::uint32_t w = 240, h = 160;
  std::vector<std::uint8_t> states(std::size_t{w} * h, 0);
  const auto fill = [&](double x0, double y0, double x1, double y1, PixelState s) {
    for (std::uint32_t j = 0; j < h; ++j) {
      for (std::uint32_t i = 0; i < w; ++i) {
        const double x = (i + 0.5) * kRoomPixelM, y = (j + 0.5) * kRoomPixelM;
        if (x >= x0 && x < x1 && y >= y0 && y < y1)
          states[j * w + i] = static_cast<std::uint8_t>(s);
      }
    }
  };
  fill(0.0, 0.0, 12.0, 8.0, PixelState::kOccupied);
  fill(0.1, 0.1, 11.9, 7.9, PixelState::kFree);
  fill(4.2, 0.1, 4.3, 5.2, PixelState::kOccupied);  // the wall half across
  fill(0.5, 3.0, 0.9, 3.4, PixelState::kOccupied);  // a pillar left of it
  fill(8.0, 5.5, 8.6, 6.1, PixelState::kOccupied);  // and one right of it
  fill(0.1, 6.0, 1.5, 7.9, PixelState::kOccupied);  // the alcove's corner block
  fill(10.5, 0.1, 11.9, 1.0, PixelState::kOccupied);
  auto map = std::make_unique<ObstacleMap>();
  (void)map->assign(w, h, kRoomPixelM, 0.0, 0.0, states);
  map->inflate(0.25);
  return map;
}

// Whether (x, y) is an occupied pixel of `map` (outside it: no, the beam is lost).
inline bool occupied_at(const ObstacleMap& map, double x, double y, bool& outside) {
  const double gx = (x - map.origin_x_m()) / map.resolution_m();
  const double gy = (y - map.origin_y_m()) / map.resolution_m();
  outside = gx < 0 || gy < 0 || gx >= map.width() || gy >= map.height();
  return !outside && map.state(static_cast<std::uint32_t>(gx), static_cast<std::uint32_t>(gy)) ==
                         PixelState::kOccupied;
}

// A UST-20LX scan from `lidar` (its pose in the map): each beam marched at 2 cm to the first
// occupied pixel, the crossing found by bisection, with normal range noise.
inline void cast_scan(const ObstacleMap& map, const PlanarPose& lidar, double noise_m,
                      hal::Random& random, hal::LidarScan& scan) {
  scan.beam_count = hal::LidarScan::kMaxBeams;
  scan.angle_min_rad = static_cast<float>(-0.75 * std::numbers::pi);
  scan.angle_increment_rad = static_cast<float>(0.25 * std::numbers::pi / 180.0);
  scan.range_min_m = 0.02f;
  scan.range_max_m = 20.0f;
  for (std::uint32_t b = 0; b < scan.beam_count; ++b) {
    const double a = lidar.yaw_rad + scan.angle_rad(b), c = std::cos(a), s = std::sin(a);
    scan.ranges_m[b] = hal::LidarScan::kNoReturn;
    bool outside = false;
    for (double r = 0.02; r < 20.0; r += 0.02) {
      if (!occupied_at(map, lidar.x_m + r * c, lidar.y_m + r * s, outside)) {
        if (outside) break;
        continue;
      }
      double lo = r - 0.02, hi = r;
      for (int k = 0; k < 6; ++k) {
        const double mid = 0.5 * (lo + hi);
        (occupied_at(map, lidar.x_m + mid * c, lidar.y_m + mid * s, outside) ? hi : lo) = mid;
      }
      scan.ranges_m[b] = static_cast<float>(hi + noise_m * random.normal());
      break;
    }
  }
}

inline double position_error_m(const PlanarPose& a, const PlanarPose& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}
inline double heading_error_rad(const PlanarPose& a, const PlanarPose& b) {
  return std::fabs(wrap_angle(a.yaw_rad - b.yaw_rad));
}

}  // namespace socnav::planner::testing
