#include "socnav/hal/sim/odometry_drift.hpp"

#include <cmath>
#include <numbers>

namespace socnav::hal::sim {

RobotPose drifted_odometry(const RobotPose& odometry, const RobotPose& from, const RobotPose& to,
                           const OdometryDrift& drift, Random& random) {
  // The step in the body frame at its start.
  const double c = std::cos(from.yaw_rad), s = std::sin(from.yaw_rad);
  const double wx = to.x_m - from.x_m, wy = to.y_m - from.y_m;
  const double forward = c * wx + s * wy, sideways = -s * wx + c * wy;
  const double turn = std::remainder(to.yaw_rad - from.yaw_rad, 2.0 * std::numbers::pi);
  const double half = 0.5 * drift.tread_m;
  const double right = (forward + half * turn) * drift.right_reading(random);
  const double left = (forward - half * turn) * drift.left_reading(random);
  const double read_forward = 0.5 * (right + left);
  const double read_turn = (right - left) / drift.tread_m;
  const double read_sideways =
      sideways * (1.0 + 0.5 * (drift.right_scale_error + drift.left_scale_error));
  // Back into the odometry frame at the step's start, as the step was taken apart.
  const double cm = std::cos(odometry.yaw_rad), sm = std::sin(odometry.yaw_rad);
  return {odometry.x_m + cm * read_forward - sm * read_sideways,
          odometry.y_m + sm * read_forward + cm * read_sideways,
          std::remainder(odometry.yaw_rad + read_turn, 2.0 * std::numbers::pi)};
}

}  // namespace socnav::hal::sim
