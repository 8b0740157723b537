#pragma once
// The simulated robot: an omnidirectional base, as the HSR's twin-caster base is, with its speed
// and acceleration limits. The path follower drives it as a unicycle (vy = 0); a give-way step
// moves it sideways.
#include <cstdint>

#include "socnav/hal/hsr.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::hal::sim {

struct RobotLimits {
  double max_speed_mps = hsr::kMaxSpeedMps;
  double max_yaw_rate_radps = hsr::kMaxYawRateRadps;
  double max_accel_mps2 = 1.0;
  double max_yaw_accel_radps2 = 3.0;
  double radius_m = hsr::kBaseRadiusM;
};

struct RobotPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

class SimRobot {
 public:
  void reset(const RobotPose& pose, const RobotLimits& limits);
  // The body-frame velocity the drives try to reach: forward, to the left, and the turn rate;
  // the translation is clamped to the speed limit as a whole, keeping its direction.
  void set_target(double vx_mps, double vy_mps, double w_radps);
  // Advances the kinematics by dt; returns the pose it would reach (the world decides whether
  // that pose is free before accepting it with `accept`).
  RobotPose predict(TimeNs dt_ns);
  // The body velocity the drives' joints give it, held until the next call: drives that ramp
  // their own joints leave the body no ramp of its own (and no limit: theirs apply).
  void set_velocity(double vx_mps, double vy_mps, double w_radps);
  void accept(const RobotPose& pose);
  // A bumper stop: velocity to zero at once, as the base's bumper does.
  void halt();

  const RobotPose& pose() const { return pose_; }
  double v_mps() const { return v_mps_; }    // forward
  double vy_mps() const { return vy_mps_; }  // to the left
  double w_radps() const { return w_radps_; }
  double speed_mps() const;
  // The velocity in the world frame.
  double world_vx_mps() const;
  double world_vy_mps() const;
  const RobotLimits& limits() const { return limits_; }
  double distance_travelled_m() const { return distance_m_; }

 private:
  RobotLimits limits_;
  RobotPose pose_;
  double v_mps_ = 0.0;
  double vy_mps_ = 0.0;
  double w_radps_ = 0.0;
  double target_v_mps_ = 0.0;
  double target_vy_mps_ = 0.0;
  double target_w_radps_ = 0.0;
  double distance_m_ = 0.0;
};

}  // namespace socnav::hal::sim
