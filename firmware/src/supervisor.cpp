#include "socnav/firmware/supervisor.hpp"

#include <cstdio>

namespace socnav::firmware {
namespace {

// Event ids of the supervisor: one per reason raised, one per reason cleared.
constexpr std::uint16_t kEventRaisedBase = 100;
constexpr std::uint16_t kEventClearedBase = 200;

bool is_down(const hal::DeviceHealth& h) {
  return h.state == hal::DeviceState::kFault || h.state == hal::DeviceState::kDisconnected ||
         h.state == hal::DeviceState::kNotStarted;
}

// Age of the newest sample, or of the supervisor's start when there has been none.
hal::TimeNs age_ns(hal::TimeNs last_ns, hal::TimeNs since_ns, hal::TimeNs now_ns) {
  return now_ns - (last_ns >= 0 ? last_ns : since_ns);
}

}  // namespace

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kDeadlineMiss:
      return "deadline-miss";
    case StopReason::kLidarStale:
      return "lidar-stale";
    case StopReason::kLidarFault:
      return "lidar-fault";
    case StopReason::kCameraStale:
      return "camera-stale";
    case StopReason::kCameraFault:
      return "camera-fault";
    case StopReason::kOdometryStale:
      return "odometry-stale";
    case StopReason::kBaseFault:
      return "base-fault";
    case StopReason::kCommandRejected:
      return "command-rejected";
    case StopReason::kOperatorStop:
      return "operator-stop";
    case StopReason::kLocalisationLost:
      return "localisation-lost";
    case StopReason::kCount:
      break;
  }
  return "?";
}

void Supervisor::reset(hal::TimeNs world_now_ns) {
  active_mask_ = 0;
  for (auto& c : clear_cycles_) c = 0;
  for (auto& s : stops_) s = 0;
  stopped_cycles_ = 0;
  forced_stops_ = 0;
  deadline_missed_since_evaluate_ = false;
  command_rejected_since_evaluate_ = false;
  operator_stop_ = false;
  started_ns_ = world_now_ns;
}

void Supervisor::raise(StopReason reason, hal::TimeNs now_ns, const char* detail) {
  const auto r = static_cast<std::size_t>(reason);
  clear_cycles_[r] = 0;
  if ((active_mask_ & bit(reason)) != 0) return;
  active_mask_ |= bit(reason);
  ++stops_[r];
  events_.record(now_ns, hal::Severity::kWarning, static_cast<std::uint16_t>(kEventRaisedBase + r),
                 "stop: %s (%s)", to_string(reason), detail);
}

void Supervisor::clear_if_recovered(StopReason reason, bool condition_now, hal::TimeNs now_ns,
                                    const char* detail) {
  if (condition_now) {
    raise(reason, now_ns, detail);
    return;
  }
  if ((active_mask_ & bit(reason)) == 0) return;
  const auto r = static_cast<std::size_t>(reason);
  if (++clear_cycles_[r] < config_.recovery_cycles) return;
  active_mask_ &= ~bit(reason);
  clear_cycles_[r] = 0;
  events_.record(now_ns, hal::Severity::kInfo, static_cast<std::uint16_t>(kEventClearedBase + r),
                 "clear: %s after %u good cycles", to_string(reason), config_.recovery_cycles);
}

bool Supervisor::evaluate(const SensorStatus& status, hal::TimeNs now_ns) {
  clear_if_recovered(StopReason::kDeadlineMiss, deadline_missed_since_evaluate_, now_ns,
                     "cycle overran its period");
  deadline_missed_since_evaluate_ = false;
  clear_if_recovered(StopReason::kCommandRejected, command_rejected_since_evaluate_, now_ns,
                     "the base refused a command");
  command_rejected_since_evaluate_ = false;

  clear_if_recovered(StopReason::kLidarFault, is_down(status.lidar), now_ns,
                     hal::to_string(status.lidar.state));
  clear_if_recovered(
      StopReason::kLidarStale,
      age_ns(status.last_scan_ns, started_ns_, now_ns) > hal::ms_to_ns(config_.lidar_timeout_ms),
      now_ns, "no new scan within the timeout");
  const bool watch_camera = status.has_camera && config_.camera_required;
  clear_if_recovered(StopReason::kCameraFault, watch_camera && is_down(status.camera), now_ns,
                     hal::to_string(status.camera.state));
  clear_if_recovered(StopReason::kCameraStale,
                     watch_camera && age_ns(status.last_frame_ns, started_ns_, now_ns) >
                                         hal::ms_to_ns(config_.camera_timeout_ms),
                     now_ns, "no new frame within the timeout");
  clear_if_recovered(StopReason::kBaseFault, is_down(status.base), now_ns,
                     hal::to_string(status.base.state));
  clear_if_recovered(StopReason::kOdometryStale,
                     age_ns(status.last_odometry_ns, started_ns_, now_ns) >
                         hal::ms_to_ns(config_.odometry_timeout_ms),
                     now_ns, "no odometry within the timeout");
  clear_if_recovered(StopReason::kLocalisationLost, status.localisation_lost, now_ns,
                     "the scan no longer places the robot on its map");
  if (active_mask_ != 0) ++stopped_cycles_;
  return active_mask_ == 0;
}

void Supervisor::set_operator_stop(bool stopped, hal::TimeNs now_ns) {
  operator_stop_ = stopped;
  if (stopped) {
    raise(StopReason::kOperatorStop, now_ns, "stop command");
  } else if (active(StopReason::kOperatorStop)) {
    // The operator's word is enough: no recovery cycles to wait out.
    active_mask_ &= ~bit(StopReason::kOperatorStop);
    events_.record(now_ns, hal::Severity::kInfo,
                   static_cast<std::uint16_t>(kEventClearedBase +
                                              static_cast<std::size_t>(StopReason::kOperatorStop)),
                   "clear: operator-stop (resume command)");
  }
}

void Supervisor::on_command_result(hal::CommandResult result, hal::TimeNs now_ns) {
  if (result != hal::CommandResult::kRejected) return;
  command_rejected_since_evaluate_ = true;
  raise(StopReason::kCommandRejected, now_ns, "the base refused a command");
}

void Supervisor::on_deadline_miss(hal::TimeNs now_ns, std::int64_t overrun_us) {
  ++forced_stops_;
  deadline_missed_since_evaluate_ = true;
  char detail[64];
  std::snprintf(detail, sizeof detail, "cycle %lld us over its period",
                static_cast<long long>(overrun_us));
  raise(StopReason::kDeadlineMiss, now_ns, detail);
  (void)base_.stop(now_ns);  // at once: the next cycle may be late too
}

}  // namespace socnav::firmware
