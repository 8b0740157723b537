#include "socnav/hal/sim/sim_base.hpp"

namespace socnav::hal::sim {

void SimBase::reset(TimeNs command_timeout_ns, const OdometryDrift& drift, std::uint64_t seed) {
  drift_ = drift;
  slip_.reseed(seed);
  odometry_ = robot_.pose();
  command_timeout_ns_ = command_timeout_ns;
  last_command_ = VelocityCommand{};
  has_command_ = false;
  watchdog_tripped_ = false;
  watchdog_stops_ = 0;
  commands_received_ = 0;
  odometry_sequence_ = 0;
  dead_ = false;
}

void SimBase::apply(TimeNs now_ns) {
  const bool fresh = has_command_ && now_ns - last_command_.stamp_ns <= command_timeout_ns_;
  if (dead_ || !fresh) {
    // The drive's own watchdog: no (valid) command, no motion.
    if (has_command_ && !watchdog_tripped_) ++watchdog_stops_;
    watchdog_tripped_ = has_command_;
    robot_.set_target(0.0, 0.0, 0.0);
    return;
  }
  watchdog_tripped_ = false;
  robot_.set_target(last_command_.vx_mps, last_command_.vy_mps, last_command_.wz_radps);
}

CommandResult SimBase::command(const VelocityCommand& cmd) {
  if (dead_) return CommandResult::kRejected;
  last_command_ = cmd;
  last_command_.stamp_ns = clock_.now_ns();  // the drive times commands by their arrival
  has_command_ = true;
  ++commands_received_;
  return CommandResult::kSent;
}

CommandResult SimBase::stop(TimeNs now_ns) {
  const CommandResult result = command(VelocityCommand::stop(now_ns));
  if (result == CommandResult::kSent) robot_.set_target(0.0, 0.0, 0.0);  // effective at once
  return result;
}

void SimBase::roll(const RobotPose& from, const RobotPose& to) {
  odometry_ = drift_.any() ? drifted_odometry(odometry_, from, to, drift_, slip_) : to;
}

ReadResult SimBase::read_odometry(Odometry& out) {
  if (dead_) return ReadResult::kUnavailable;
  const RobotPose& pose = odometry_;
  out.stamp_ns = clock_.now_ns();
  out.sequence = ++odometry_sequence_;
  out.x_m = pose.x_m;
  out.y_m = pose.y_m;
  out.yaw_rad = pose.yaw_rad;
  out.vx_mps = static_cast<float>(robot_.v_mps());
  out.vy_mps = static_cast<float>(robot_.vy_mps());
  out.wz_radps = static_cast<float>(robot_.w_radps());
  return ReadResult::kNew;
}

DeviceHealth SimBase::health() const {
  DeviceHealth health;
  health.state = dead_ ? DeviceState::kDisconnected : DeviceState::kOk;
  return health;
}

}  // namespace socnav::hal::sim
