#pragma once
// The safety supervisor. It decides, every cycle, whether the base may move, and stops it at once
// (not at the next cycle) when a deadline is missed. Reasons latch until the condition has been
// clear for `recovery_cycles` cycles, so a flickering sensor does not make the robot lurch.
#include <cstdint>

#include "socnav/firmware/executive.hpp"
#include "socnav/firmware/supervisor_config.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/device_health.hpp"
#include "socnav/hal/event_log.hpp"

namespace socnav::firmware {

enum class StopReason : std::uint8_t {
  kDeadlineMiss,
  kLidarStale,
  kLidarFault,
  kCameraStale,
  kCameraFault,
  kOdometryStale,
  kBaseFault,
  kCommandRejected,
  kOperatorStop,  // the command channel's stop, until its resume
  kLocalisationLost,
  kCount,
};
inline constexpr std::size_t kStopReasonCount = static_cast<std::size_t>(StopReason::kCount);
const char* to_string(StopReason reason);

// What the sense stage saw, for the freshness checks. Times are on the world clock.
struct SensorStatus {
  hal::TimeNs last_scan_ns = -1;  // -1: none yet
  hal::TimeNs last_frame_ns = -1;
  hal::TimeNs last_odometry_ns = -1;
  hal::DeviceHealth lidar;
  hal::DeviceHealth camera;
  hal::DeviceHealth base;
  bool has_camera = false;
  // The localiser has lost the robot on its map: the pose the planner and the follower use is
  // not to be driven on (never set while localisation is off).
  bool localisation_lost = false;
  // While it searches the map for the robot, the localiser asks the base to turn on the spot at
  // this rate (0: no turn): the scan all round is what tells one place from another.
  float search_turn_radps = 0.0f;
};

class Supervisor final : public DeadlineHandler {
 public:
  Supervisor(hal::Base& base, hal::EventLog& events) : base_(base), events_(events) {}

  void configure(const SupervisorConfig& config) { config_ = config; }
  void reset(hal::TimeNs world_now_ns);

  // Checks the sensors and the base; returns whether motion is allowed this cycle.
  bool evaluate(const SensorStatus& status, hal::TimeNs world_now_ns);
  // A command the base refused counts as a fault of the base link.
  void on_command_result(hal::CommandResult result, hal::TimeNs world_now_ns);
  // The operator's stop (held until resumed) and resume, from the command channel.
  void set_operator_stop(bool stopped, hal::TimeNs world_now_ns);
  // From the executive, the moment a cycle overran: stop now, say why.
  void on_deadline_miss(hal::TimeNs world_now_ns, std::int64_t overrun_us) override;

  bool motion_allowed() const { return active_mask_ == 0; }
  // A turn on the spot, the localiser's search, is allowed when lost localisation is the only
  // stop: the base is round, so a turn in place sweeps no floor it does not already cover.
  bool turn_on_spot_allowed() const { return active_mask_ == bit(StopReason::kLocalisationLost); }
  // The active stops, one bit per StopReason.
  std::uint32_t active_mask() const { return active_mask_; }
  bool active(StopReason reason) const { return (active_mask_ & bit(reason)) != 0; }
  std::uint64_t stop_count(StopReason reason) const {
    return stops_[static_cast<std::size_t>(reason)];
  }
  std::uint64_t stopped_cycles() const { return stopped_cycles_; }
  std::uint64_t forced_stops() const { return forced_stops_; }

 private:
  static std::uint32_t bit(StopReason r) { return 1u << static_cast<std::uint32_t>(r); }
  void raise(StopReason reason, hal::TimeNs now_ns, const char* detail);
  // Raises `reason` while the condition holds; clears it after recovery_cycles without it.
  void clear_if_recovered(StopReason reason, bool condition_now, hal::TimeNs now_ns,
                          const char* detail);

  hal::Base& base_;
  hal::EventLog& events_;
  SupervisorConfig config_;
  std::uint32_t active_mask_ = 0;
  std::uint32_t clear_cycles_[kStopReasonCount] = {};
  std::uint64_t stops_[kStopReasonCount] = {};
  std::uint64_t stopped_cycles_ = 0;
  std::uint64_t forced_stops_ = 0;
  bool deadline_missed_since_evaluate_ = false;
  bool command_rejected_since_evaluate_ = false;
  bool operator_stop_ = false;
  hal::TimeNs started_ns_ = 0;
};

}  // namespace socnav::firmware
