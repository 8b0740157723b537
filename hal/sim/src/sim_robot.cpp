#include "socnav/hal/sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace socnav::hal::sim {
namespace {

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

void SimRobot::reset(const RobotPose& pose, const RobotLimits& limits) {
  limits_ = limits;
  pose_ = pose;
  v_mps_ = vy_mps_ = w_radps_ = target_v_mps_ = target_vy_mps_ = target_w_radps_ = 0.0;
  distance_m_ = 0.0;
}

void SimRobot::set_target(double vx_mps, double vy_mps, double w_radps) {
  const double speed = std::hypot(vx_mps, vy_mps);
  const double scale = speed > limits_.max_speed_mps ? limits_.max_speed_mps / speed : 1.0;
  target_v_mps_ = vx_mps * scale;
  target_vy_mps_ = vy_mps * scale;
  target_w_radps_ = std::clamp(w_radps, -limits_.max_yaw_rate_radps, limits_.max_yaw_rate_radps);
}

void SimRobot::set_velocity(double vx_mps, double vy_mps, double w_radps) {
  v_mps_ = target_v_mps_ = vx_mps;
  vy_mps_ = target_vy_mps_ = vy_mps;
  w_radps_ = target_w_radps_ = w_radps;
}

RobotPose SimRobot::predict(TimeNs dt_ns) {
  const double dt_s = ns_to_s(dt_ns);
  v_mps_ = approach(v_mps_, target_v_mps_, limits_.max_accel_mps2 * dt_s);
  vy_mps_ = approach(vy_mps_, target_vy_mps_, limits_.max_accel_mps2 * dt_s);
  w_radps_ = approach(w_radps_, target_w_radps_, limits_.max_yaw_accel_radps2 * dt_s);
  // Midpoint integration: exact enough at millisecond steps.
  const double mid_yaw = pose_.yaw_rad + 0.5 * w_radps_ * dt_s;
  const double c = std::cos(mid_yaw), s = std::sin(mid_yaw);
  RobotPose next = pose_;
  next.x_m += (v_mps_ * c - vy_mps_ * s) * dt_s;
  next.y_m += (v_mps_ * s + vy_mps_ * c) * dt_s;
  next.yaw_rad = std::remainder(pose_.yaw_rad + w_radps_ * dt_s, 2.0 * std::numbers::pi);
  return next;
}

void SimRobot::accept(const RobotPose& pose) {
  distance_m_ += std::hypot(pose.x_m - pose_.x_m, pose.y_m - pose_.y_m);
  pose_ = pose;
}

void SimRobot::halt() {
  v_mps_ = vy_mps_ = w_radps_ = 0.0;
}

double SimRobot::speed_mps() const {
  return std::hypot(v_mps_, vy_mps_);
}

double SimRobot::world_vx_mps() const {
  return v_mps_ * std::cos(pose_.yaw_rad) - vy_mps_ * std::sin(pose_.yaw_rad);
}

double SimRobot::world_vy_mps() const {
  return v_mps_ * std::sin(pose_.yaw_rad) + vy_mps_ * std::cos(pose_.yaw_rad);
}

}  // namespace socnav::hal::sim
