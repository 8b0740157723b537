#pragma once
// The HSR-class omni-base as hal::Base: three CiA 402 drives (right wheel, left wheel, roll) on
// one CAN bus, driven as a CANopen master.
//
// Bring-up (bring_up_step, bounded, before the loop): NMT reset of every node, each node's
// boot-up within boot_timeout, its set-up by SDO (heartbeat, PDO maps, mode, ramps, and the mode
// read back from 0x6061), NMT start,
// then the 402 states up to operation enabled through the PDOs. A failure names the node.
//
// In the loop nothing blocks or allocates. read_odometry() reads whatever came (TPDOs,
// heartbeats, EMCYs, error frames), checks the heartbeats and the command watchdog, and quick
// stops every drive the moment anything is wrong: a drive fault (its EMCY, or its statusword),
// a lost heartbeat, bus-off, a node that booted again (which it then configures again, one SDO
// a cycle, and starts), or no fresh command within command_timeout. command() turns the body
// twist into joint rates, sends the RPDOs, then one SYNC: the drives take the new targets and
// sample what they report at that SYNC.
#include <array>
#include <cstddef>
#include <cstdint>

#include "socnav/drivers/base/can_port.hpp"
#include "socnav/drivers/base/caster_odometry.hpp"
#include "socnav/drivers/base/cia402.hpp"
#include "socnav/drivers/base/drive_pdo.hpp"
#include "socnav/drivers/base/heartbeat_monitor.hpp"
#include "socnav/drivers/base/sdo_sequence.hpp"
#include "socnav/drivers/base/twin_caster.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::drivers::base {

enum class Joint : std::uint8_t { kRightWheel, kLeftWheel, kRoll };
inline constexpr std::size_t kJointCount = 3;

struct CanopenBaseConfig {
  std::array<std::uint8_t, kJointCount> nodes{1, 2, 3};  // right wheel, left wheel, roll
  TwinCasterGeometry geometry;
  double counts_per_rad = kDefaultCountsPerRad;
  std::int8_t mode = kModeCyclicSynchronousVelocity;
  // The body's own ramp: each cycle's twist differs from the last sent by at most this much a
  // second, so that the three joints change together (the drives' ramps below are only limits).
  double accel_mps2 = 1.0;
  double yaw_accel_radps2 = 3.0;
  double wheel_accel_radps2 = 60.0;  // the drives' own limits (0x6083, 0x6084)
  double roll_accel_radps2 = 30.0;
  double quick_stop_factor = 3.0;  // quick-stop deceleration, as a multiple of the ramp
  std::uint16_t heartbeat_ms = 50;
  hal::TimeNs heartbeat_timeout_ns = 150 * hal::kNsPerMs;  // three heartbeats missed
  hal::TimeNs boot_timeout_ns = 2 * hal::kNsPerS;
  hal::TimeNs sdo_timeout_ns = 100 * hal::kNsPerMs;
  hal::TimeNs enable_timeout_ns = 1 * hal::kNsPerS;
  hal::TimeNs command_timeout_ns = 200 * hal::kNsPerMs;  // two cycles
  hal::TimeNs cycle_ns = 100 * hal::kNsPerMs;            // the loop's period, one SYNC each
  hal::TimeNs fault_reset_interval_ns = 1 * hal::kNsPerS;
};

// Why the base is stopped, most serious first.
enum class BaseStopCause : std::uint8_t {
  kNone,
  kBusOff,
  kHeartbeatLost,
  kNodeRebooted,
  kDriveFault,
  kSdoFailure,
  kNoFeedback,  // no TPDO from a node since the last SYNC but one
  kCommandTimeout,
  kStopRequested,
};
const char* to_string(BaseStopCause cause);

struct DriveNodeStatus {
  std::uint8_t id = 0;
  DriveState state = DriveState::kNotReadyToSwitchOn;
  std::uint16_t statusword = 0;
  std::uint16_t controlword = 0;  // the last one sent
  std::int32_t velocity_actual = 0;
  std::int32_t position_actual = 0;
  hal::TimeNs feedback_ns = -1;  // the SYNC of its last TPDO1
  std::uint16_t error_code = 0;  // 0x603F, from TPDO2
  std::uint16_t emcy_code = 0;   // the last EMCY's error code (0: reset or none)
  std::uint32_t emcy_count = 0;
  // An EMCY with a code stops the base at once, until a statusword sampled after it tells a
  // fault (the fault state then holds the stop) from a warning.
  bool emcy_pending = false;
  hal::TimeNs emcy_ns = 0;
  std::uint32_t faults = 0;  // entries into the fault state
};

class CanopenBase final : public hal::Base {
 public:
  enum class BringUp : std::uint8_t { kRunning, kDone, kFailed };

  explicit CanopenBase(const hal::Clock& clock) : clock_(clock) {}

  // Takes the bus; checks the configuration (distinct node ids 1..127, a caster offset).
  hal::Status open(CanPort& port, const CanopenBaseConfig& config);
  // One turn of the bring-up at `now_ns` (its own time: a simulated bus needs none to pass).
  BringUp bring_up_step(hal::TimeNs now_ns);
  const hal::FixedString<160>& bring_up_error() const { return error_; }
  // Bring-up on a real bus: turns until done, waiting on the port between them, within the
  // configured timeouts.
  hal::Status bring_up();
  // After the bring-up: the watchdogs count from now (the loop's clock).
  void begin_operation();

  hal::CommandResult command(const hal::VelocityCommand& cmd) override;
  hal::CommandResult stop(hal::TimeNs now_ns) override;
  hal::ReadResult read_odometry(hal::Odometry& out) override;
  hal::DeviceHealth health() const override;

  bool operational() const { return phase_ == Phase::kOperational; }
  BaseStopCause stop_cause() const { return cause_; }
  const DriveNodeStatus& node(Joint joint) const { return nodes_[static_cast<std::size_t>(joint)]; }
  const HeartbeatMonitor& heartbeats() const { return heartbeats_; }
  const CanBusHealth& bus() const { return port_->health(); }
  std::uint32_t bus_errors() const;
  std::uint32_t watchdog_stops() const { return watchdog_stops_; }
  std::uint32_t reconfigurations() const { return reconfigurations_; }
  std::uint32_t syncs() const { return syncs_; }
  const CasterOdometry& odometry() const { return odometry_; }
  // Of the last command sent: the body twist (ramped, saturated) and its joint rates.
  const BodyTwist& commanded_twist() const { return sent_twist_; }
  const JointRates& commanded_rates() const { return commanded_; }

 private:
  enum class Phase : std::uint8_t {
    kClosed,
    kAwaitBoot,
    kConfigure,
    kEnable,
    kOperational,
    kFailed
  };

  void receive_all(hal::TimeNs now_ns);
  void take(const CanFrame& frame, hal::TimeNs now_ns);
  // The most serious reason to stop now, from what was received.
  BaseStopCause assess(hal::TimeNs now_ns) const;
  // RPDOs (controlword, target) to every node, then one SYNC.
  void send_cycle(const JointRates& rates, bool quick_stop, hal::TimeNs now_ns);
  void start_configuring(std::size_t joint);
  // A joint whose node booted again since it was configured, or -1.
  int rebooted_joint() const;
  // Configures a rebooted node again, one SDO a call, then starts it: in the loop, no blocking.
  void reconfigure(hal::TimeNs now_ns);
  void fail(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  bool all_enabled() const;
  bool feedback_complete() const;

  const hal::Clock& clock_;
  CanPort* port_ = nullptr;
  CanopenBaseConfig config_;
  Phase phase_ = Phase::kClosed;
  hal::TimeNs phase_started_ns_ = 0;
  std::array<DriveNodeStatus, kJointCount> nodes_{};
  std::array<bool, kJointCount> booted_{};
  std::array<bool, kJointCount> fresh_velocity_{};
  std::array<bool, kJointCount> fresh_position_{};
  std::array<std::array<SdoWrite, kDriveSetupWrites>, kJointCount> setup_{};
  std::array<std::span<const SdoWrite>, kJointCount> setup_used_{};
  std::size_t configuring_ = 0;
  SdoSequence sdo_;
  HeartbeatMonitor heartbeats_;
  CasterOdometry odometry_;
  hal::FixedString<160> error_;
  BaseStopCause cause_ = BaseStopCause::kNone;
  hal::VelocityCommand last_command_;
  hal::TimeNs last_command_ns_ = 0;
  hal::TimeNs last_sync_ns_ = -1;
  hal::TimeNs previous_sync_ns_ = -1;
  hal::TimeNs last_fault_reset_ns_ = 0;
  std::array<std::uint32_t, kJointCount> reboots_seen_{};
  bool stop_requested_ = false;
  bool sdo_failed_ = false;
  bool reconfiguring_ = false;
  std::uint32_t reconfigurations_ = 0;
  JointRates commanded_;
  BodyTwist sent_twist_;  // the ramped twist of the last command
  std::uint32_t watchdog_stops_ = 0;
  std::uint32_t syncs_ = 0;
};

}  // namespace socnav::drivers::base
