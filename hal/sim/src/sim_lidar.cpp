#include "socnav/hal/sim/sim_lidar.hpp"

#include <algorithm>
#include <cmath>

#include "ray_geometry.hpp"
#include "socnav/hal/sim/sim_map.hpp"

namespace socnav::hal::sim {
namespace {

constexpr float kWallIntensity = 3000.0f;
constexpr float kLegIntensity = 1200.0f;  // cloth returns less than painted walls

}  // namespace

void SimLidar::reset(const LidarModel& model, std::uint64_t seed) {
  model_ = model;
  model_.beam_count = std::min(model_.beam_count, LidarScan::kMaxBeams);
  rng_.reseed(seed);
  latest_ = LidarScan{};
  link_.reset();
}

void SimLidar::render(const SimMap& map, std::span<const SimPerson> people, const RobotPose& robot,
                      TimeNs stamp_ns) {
  if (!link_.delivering()) return;
  const double c = std::cos(robot.yaw_rad);
  const double s = std::sin(robot.yaw_rad);
  const double sx = robot.x_m + c * model_.mount_x_m - s * model_.mount_y_m;
  const double sy = robot.y_m + s * model_.mount_x_m + c * model_.mount_y_m;
  const double sensor_yaw = robot.yaw_rad + model_.mount_yaw_rad;

  latest_.stamp_ns = stamp_ns;
  latest_.sequence = static_cast<std::uint32_t>(stamp_ns / model_.period_ns);
  latest_.beam_count = model_.beam_count;
  latest_.angle_min_rad = static_cast<float>(model_.angle_min_rad);
  latest_.angle_increment_rad = static_cast<float>(model_.angle_increment_rad);
  latest_.range_min_m = static_cast<float>(model_.range_min_m);
  latest_.range_max_m = static_cast<float>(model_.range_max_m);
  latest_.scan_period_s = static_cast<float>(ns_to_s(model_.period_ns));

  for (std::uint32_t beam = 0; beam < model_.beam_count; ++beam) {
    const double angle = sensor_yaw + model_.angle_min_rad + model_.angle_increment_rad * beam;
    const double dx = std::cos(angle);
    const double dy = std::sin(angle);
    double range = map.cast_ray(sx, sy, angle, model_.range_max_m);
    float intensity = range >= 0.0 ? kWallIntensity : 0.0f;
    for (const SimPerson& person : people) {
      Point2 legs[2];
      person.legs(legs[0], legs[1]);
      for (const Point2& leg : legs) {
        const double t =
            ray_circle_distance(sx, sy, dx, dy, leg.x_m, leg.y_m, SimPerson::kLegRadiusM);
        if (t > 0.0 && (range < 0.0 || t < range)) {
          range = t;
          intensity = kLegIntensity;
        }
      }
    }
    if (range >= 0.0) range += rng_.normal(0.0, model_.range_noise_sigma_m);
    const bool valid = range >= model_.range_min_m && range <= model_.range_max_m;
    latest_.ranges_m[beam] = valid ? static_cast<float>(range) : LidarScan::kNoReturn;
    latest_.intensities[beam] = valid ? intensity : 0.0f;
  }
  link_.publish(latest_.sequence);
}

ReadResult SimLidar::read_latest(LidarScan& out) {
  const ReadResult result = link_.take();
  if (result == ReadResult::kNew) out = latest_;
  return result;
}

}  // namespace socnav::hal::sim
