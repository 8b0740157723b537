#include "socnav/firmware/map_frame.hpp"

#include <cmath>
#include <numbers>

namespace socnav::firmware {

const char* to_string(PoseSource source) {
  switch (source) {
    case PoseSource::kNone:
      return "none";
    case PoseSource::kConfiguration:
      return "odometry from the configured initial pose";
    case PoseSource::kCommand:
      return "odometry from a set_pose command";
    case PoseSource::kLocaliser:
      return "odometry from the localiser's estimate";
  }
  return "?";
}

void MapFrame::anchor(const MapPose& pose, const hal::Odometry& odometry, PoseSource source) {
  yaw_rad_ = pose.yaw_rad - odometry.yaw_rad;
  cos_ = std::cos(yaw_rad_);
  sin_ = std::sin(yaw_rad_);
  x_m_ = pose.x_m - (cos_ * odometry.x_m - sin_ * odometry.y_m);
  y_m_ = pose.y_m - (sin_ * odometry.x_m + cos_ * odometry.y_m);
  source_ = source;
  ++version_;
}

void MapFrame::correct(const MapPose& pose, const hal::Odometry& odometry,
                       const hal::Odometry& now) {
  const hal::Odometry before = to_map(now);
  const std::uint32_t version = version_;
  anchor(pose, odometry, PoseSource::kLocaliser);
  const hal::Odometry after = to_map(now);
  const bool jump =
      std::hypot(after.x_m - before.x_m, after.y_m - before.y_m) > kJumpM ||
      std::fabs(std::remainder(after.yaw_rad - before.yaw_rad, 2.0 * std::numbers::pi)) > kJumpRad;
  if (!jump) version_ = version;
}

hal::Odometry MapFrame::to_map(const hal::Odometry& odometry) const {
  hal::Odometry out = odometry;
  out.x_m = cos_ * odometry.x_m - sin_ * odometry.y_m + x_m_;
  out.y_m = sin_ * odometry.x_m + cos_ * odometry.y_m + y_m_;
  out.yaw_rad = std::remainder(odometry.yaw_rad + yaw_rad_, 2.0 * std::numbers::pi);
  return out;
}

}  // namespace socnav::firmware
