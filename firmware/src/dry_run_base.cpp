#include "socnav/firmware/dry_run_base.hpp"

#include <cmath>

namespace socnav::firmware {
namespace {

// Below this a change of command is not worth a log line (the follower's rounding).
constexpr float kLoggedChange = 1e-3f;

bool differs(const hal::VelocityCommand& a, const hal::VelocityCommand& b) {
  return std::abs(a.vx_mps - b.vx_mps) > kLoggedChange ||
         std::abs(a.vy_mps - b.vy_mps) > kLoggedChange ||
         std::abs(a.wz_radps - b.wz_radps) > kLoggedChange;
}

}  // namespace

hal::CommandResult DryRunBase::command(const hal::VelocityCommand& cmd) {
  ++commands_;
  if (!cmd.is_stop()) ++moving_commands_;
  if (!any_ || differs(cmd, last_)) (void)log_.push(cmd);  // full: the oldest goes, counted
  last_ = cmd;
  any_ = true;
  return hal::CommandResult::kSent;
}

hal::CommandResult DryRunBase::stop(hal::TimeNs now_ns) {
  ++stops_;
  return command(hal::VelocityCommand::stop(now_ns));
}

hal::ReadResult DryRunBase::read_odometry(hal::Odometry& out) {
  out = hal::Odometry{};
  out.stamp_ns = clock_.now_ns();
  out.sequence = ++sequence_;
  return hal::ReadResult::kNew;
}

hal::DeviceHealth DryRunBase::health() const {
  hal::DeviceHealth h;
  h.state = hal::DeviceState::kOk;
  return h;
}

}  // namespace socnav::firmware
