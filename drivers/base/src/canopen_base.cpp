#include "socnav/drivers/base/canopen_base.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>

#include "socnav/drivers/base/canopen_frames.hpp"

namespace socnav::drivers::base {
namespace {

// During bring-up a SYNC goes out when every node answered the last, or after this long.
constexpr hal::TimeNs kBringUpSyncRetryNs = 10 * hal::kNsPerMs;
// Each bring-up turn waits at most this long on a real bus.
constexpr hal::TimeNs kBringUpWaitNs = 5 * hal::kNsPerMs;

std::int32_t to_counts(double rate_radps, double per_radps) {
  return static_cast<std::int32_t>(std::lround(rate_radps * per_radps));
}

double toward(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

bool is_fault(DriveState s) {
  return s == DriveState::kFault || s == DriveState::kFaultReactionActive;
}

}  // namespace

const char* to_string(BaseStopCause cause) {
  switch (cause) {
    case BaseStopCause::kNone:
      return "none";
    case BaseStopCause::kBusOff:
      return "bus-off";
    case BaseStopCause::kHeartbeatLost:
      return "heartbeat lost";
    case BaseStopCause::kNodeRebooted:
      return "node rebooted";
    case BaseStopCause::kDriveFault:
      return "drive fault";
    case BaseStopCause::kSdoFailure:
      return "SDO failure";
    case BaseStopCause::kNoFeedback:
      return "no feedback";
    case BaseStopCause::kCommandTimeout:
      return "command timeout";
    case BaseStopCause::kStopRequested:
      return "stop requested";
  }
  return "unknown";
}

hal::Status CanopenBase::open(CanPort& port, const CanopenBaseConfig& config) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const std::uint8_t id = config.nodes[j];
    if (id == 0 || id > kMaxNodeId) {
      return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                              "base: node id %u is not a CANopen node id (1 to 127)", id);
    }
    for (std::size_t k = 0; k < j; ++k) {
      if (config.nodes[k] == id) {
        return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                                "base: node id %u is given to two joints", id);
      }
    }
  }
  if (!(std::abs(config.geometry.caster_offset_m) > 1e-3) ||
      !(config.geometry.wheel_radius_m > 0.0) || !(config.geometry.tread_m > 0.0)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "base: a twin-caster base needs a wheel radius, a tread and a caster "
                            "offset above zero (the offset is what makes it holonomic)");
  }
  if (!port.is_open()) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "base: the CAN port is not open");
  }
  port_ = &port;
  config_ = config;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const double accel = j == static_cast<std::size_t>(Joint::kRoll) ? config.roll_accel_radps2
                                                                     : config.wheel_accel_radps2;
    DriveSettings s;
    s.mode = config.mode;
    s.heartbeat_ms = config.heartbeat_ms;
    s.acceleration = static_cast<std::uint32_t>(accel * config.counts_per_rad);
    s.deceleration = s.acceleration;
    s.quick_stop_deceleration =
        static_cast<std::uint32_t>(accel * config.quick_stop_factor * config.counts_per_rad);
    setup_used_[j] = drive_setup(config.nodes[j], s, setup_[j]);
    if (setup_used_[j].empty()) {
      return hal::Error::make(hal::ErrorCode::kCapacity,
                              "base: node %u's set-up is more than the %zu SDO requests it may "
                              "take",
                              config.nodes[j], kDriveSetupWrites);
    }
    nodes_[j] = DriveNodeStatus{};
    nodes_[j].id = config.nodes[j];
  }
  phase_ = Phase::kClosed;
  cause_ = BaseStopCause::kNone;
  error_.assign("");
  heartbeats_ = HeartbeatMonitor{};
  odometry_.reset(config.geometry, config.counts_per_rad);
  booted_ = {};
  reboots_seen_ = {};
  last_sync_ns_ = previous_sync_ns_ = -1;
  syncs_ = 0;
  watchdog_stops_ = 0;
  sdo_failed_ = false;
  stop_requested_ = false;
  reconfiguring_ = false;
  // The ramp starts from rest: the drives come up from their power-on state. A ramp that began
  // at the last session's twist would move a base that was only told to stop.
  last_command_ = hal::VelocityCommand{};
  commanded_ = {};
  sent_twist_ = {};
  return hal::Status::success();
}

void CanopenBase::fail(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  error_.vformat(fmt, args);
  va_end(args);
  phase_ = Phase::kFailed;
}

void CanopenBase::start_configuring(std::size_t joint) {
  configuring_ = joint;
  sdo_.start(config_.nodes[joint], setup_used_[joint], config_.sdo_timeout_ns);
}

CanopenBase::BringUp CanopenBase::bring_up_step(hal::TimeNs now_ns) {
  if (port_ == nullptr) {
    error_.assign("base: open() first");
    return BringUp::kFailed;
  }
  if (phase_ == Phase::kClosed) {
    // Every node starts from its power-on state, whatever a previous run left.
    (void)port_->send(nmt_frame(NmtCommand::kResetNode, 0));
    phase_ = Phase::kAwaitBoot;
    phase_started_ns_ = now_ns;
  }
  receive_all(now_ns);
  switch (phase_) {
    case Phase::kAwaitBoot:
      for (std::size_t j = 0; j < kJointCount; ++j) {
        if (booted_[j]) continue;
        if (now_ns - phase_started_ns_ > config_.boot_timeout_ns) {
          fail("node %u: no boot-up within %.1f s", config_.nodes[j],
               hal::ns_to_s(config_.boot_timeout_ns));
        }
        return phase_ == Phase::kFailed ? BringUp::kFailed : BringUp::kRunning;
      }
      phase_ = Phase::kConfigure;
      start_configuring(0);
      [[fallthrough]];
    case Phase::kConfigure:
      sdo_.service(*port_, now_ns);
      if (sdo_.state() == SdoSequence::State::kFailed) {
        fail("%s", sdo_.failure().c_str());
        return BringUp::kFailed;
      }
      if (sdo_.state() != SdoSequence::State::kDone) return BringUp::kRunning;
      if (configuring_ + 1 < kJointCount) {
        start_configuring(configuring_ + 1);
        sdo_.service(*port_, now_ns);
        return BringUp::kRunning;
      }
      for (std::uint8_t id : config_.nodes)
        (void)heartbeats_.watch(id, config_.heartbeat_timeout_ns, now_ns);  // ids checked
      (void)port_->send(nmt_frame(NmtCommand::kStart, 0));
      phase_ = Phase::kEnable;
      phase_started_ns_ = now_ns;
      last_sync_ns_ = -1;
      [[fallthrough]];
    case Phase::kEnable: {
      heartbeats_.check(now_ns);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        const NodeHeartbeat* beat = heartbeats_.node(config_.nodes[j]);
        if (beat != nullptr && beat->silent) {
          fail("node %u: heartbeat lost during bring-up", config_.nodes[j]);
          return BringUp::kFailed;
        }
      }
      if (all_enabled() && feedback_complete()) {
        phase_ = Phase::kOperational;
        return BringUp::kDone;
      }
      if (now_ns - phase_started_ns_ > config_.enable_timeout_ns) {
        for (const DriveNodeStatus& n : nodes_) {
          if (n.state == DriveState::kOperationEnabled) continue;
          fail("node %u: not operation enabled within %.1f s (it is %s)", n.id,
               hal::ns_to_s(config_.enable_timeout_ns), to_string(n.state));
          break;
        }
        if (phase_ != Phase::kFailed) fail("base: no feedback from every node after enabling");
        return BringUp::kFailed;
      }
      if (last_sync_ns_ < 0 || feedback_complete() ||
          now_ns - last_sync_ns_ > kBringUpSyncRetryNs) {
        fresh_velocity_ = {};
        fresh_position_ = {};
        send_cycle(JointRates{}, false, now_ns);
      }
      return BringUp::kRunning;
    }
    case Phase::kOperational:
      return BringUp::kDone;
    case Phase::kClosed:
    case Phase::kFailed:
      break;
  }
  return BringUp::kFailed;
}

hal::Status CanopenBase::bring_up() {
  for (;;) {
    switch (bring_up_step(clock_.now_ns())) {
      case BringUp::kDone:
        begin_operation();
        return hal::Status::success();
      case BringUp::kFailed:
        return hal::Error::make(hal::ErrorCode::kUnavailable, "%s", error_.c_str());
      case BringUp::kRunning:
        (void)port_->wait_readable(kBringUpWaitNs);  // every step's timeout bounds this loop
        break;
    }
  }
}

void CanopenBase::begin_operation() {
  const hal::TimeNs now = clock_.now_ns();
  for (std::uint8_t id : config_.nodes)
    (void)heartbeats_.watch(id, config_.heartbeat_timeout_ns, now);
  last_command_ns_ = now;
  last_sync_ns_ = previous_sync_ns_ = now;
  for (DriveNodeStatus& n : nodes_) n.feedback_ns = now;
  reboots_seen_ = {};
  last_fault_reset_ns_ = now - config_.fault_reset_interval_ns;  // a fault may be reset at once
  cause_ = BaseStopCause::kNone;
}

void CanopenBase::receive_all(hal::TimeNs now_ns) {
  CanFrame frame;
  // Bounded: the port hands out what is queued (a bus can fill it no faster than it drains).
  for (int k = 0; k < 256 && port_->receive(frame); ++k) take(frame, now_ns);
}

void CanopenBase::take(const CanFrame& frame, hal::TimeNs now_ns) {
  if (sdo_.note(frame)) return;
  if (const std::optional<Heartbeat> beat = decode_heartbeat(frame)) {
    (void)heartbeats_.note(frame, now_ns);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (config_.nodes[j] != beat->node || beat->state != NmtState::kBootUp) continue;
      booted_[j] = true;
      // A node that boots at bring-up is in its power-on state: what it reported before (a TPDO
      // still queued from before the reset) no longer holds, and must not pass for its
      // enabling. (A node that reboots in the loop stops the base until it is configured again.)
      if (phase_ != Phase::kAwaitBoot) continue;
      nodes_[j].state = DriveState::kNotReadyToSwitchOn;
      nodes_[j].statusword = 0;
      fresh_velocity_[j] = fresh_position_[j] = false;
    }
    return;
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    DriveNodeStatus& n = nodes_[j];
    if (const std::optional<DriveFeedback> fb = decode_tpdo1(frame, n.id)) {
      const bool was_fault = is_fault(n.state);
      n.statusword = fb->statusword;
      n.state = drive_state(fb->statusword);
      if (is_fault(n.state) && !was_fault) ++n.faults;
      n.velocity_actual = fb->velocity_actual;
      n.feedback_ns = last_sync_ns_;
      fresh_velocity_[j] = true;
      // Sampled at a SYNC sent after the EMCY came: the drive's own state now says whether it
      // was a fault (the state holds the stop) or a warning (it lifts).
      if (n.emcy_pending && last_sync_ns_ >= n.emcy_ns) n.emcy_pending = false;
      return;
    }
    if (const std::optional<DrivePosition> position = decode_tpdo2(frame, n.id)) {
      n.position_actual = position->position_actual;
      n.error_code = position->error_code;
      fresh_position_[j] = true;
      return;
    }
    if (const std::optional<Emergency> emcy = decode_emergency(frame); emcy && emcy->node == n.id) {
      n.emcy_code = emcy->error_code;
      ++n.emcy_count;
      n.emcy_pending = emcy->error_code != 0;
      n.emcy_ns = now_ns;
      return;
    }
  }
}

bool CanopenBase::all_enabled() const {
  for (const DriveNodeStatus& n : nodes_) {
    if (n.state != DriveState::kOperationEnabled) return false;
  }
  return true;
}

bool CanopenBase::feedback_complete() const {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!fresh_velocity_[j] || !fresh_position_[j]) return false;
  }
  return true;
}

BaseStopCause CanopenBase::assess(hal::TimeNs now_ns) const {
  if (port_->health().bus_off) return BaseStopCause::kBusOff;
  // A rebooted node may be silent until configured: its reboot explains the silence.
  if (rebooted_joint() >= 0 || reconfiguring_) return BaseStopCause::kNodeRebooted;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const NodeHeartbeat* beat = heartbeats_.node(config_.nodes[j]);
    if (beat != nullptr && beat->silent) return BaseStopCause::kHeartbeatLost;
  }
  for (const DriveNodeStatus& n : nodes_) {
    if (is_fault(n.state) || n.emcy_pending) return BaseStopCause::kDriveFault;
  }
  if (sdo_failed_) return BaseStopCause::kSdoFailure;
  for (const DriveNodeStatus& n : nodes_) {
    // One SYNC may go unanswered (a late frame); two may not.
    if (n.feedback_ns < previous_sync_ns_) return BaseStopCause::kNoFeedback;
  }
  if (stop_requested_) return BaseStopCause::kStopRequested;
  // Two cycles' timeout: the second read without a command in between stops the base.
  if (now_ns - last_command_ns_ >= config_.command_timeout_ns)
    return BaseStopCause::kCommandTimeout;
  return BaseStopCause::kNone;
}

int CanopenBase::rebooted_joint() const {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const NodeHeartbeat* beat = heartbeats_.node(config_.nodes[j]);
    if (beat != nullptr && beat->reboots > reboots_seen_[j]) return static_cast<int>(j);
  }
  return -1;
}

void CanopenBase::reconfigure(hal::TimeNs now_ns) {
  if (sdo_failed_) return;  // a standing fault: the set-up was refused
  if (!reconfiguring_) {
    const int j = rebooted_joint();
    if (j < 0) return;
    start_configuring(static_cast<std::size_t>(j));
    reconfiguring_ = true;
  }
  sdo_.service(*port_, now_ns);
  if (sdo_.state() == SdoSequence::State::kFailed) {
    error_.assign(sdo_.failure().view());
    sdo_failed_ = true;
    reconfiguring_ = false;
    return;
  }
  if (sdo_.state() != SdoSequence::State::kDone) return;
  const std::uint8_t id = config_.nodes[configuring_];
  (void)port_->send(nmt_frame(NmtCommand::kStart, id));
  reboots_seen_[configuring_] = heartbeats_.node(id)->reboots;  // watched since bring-up
  nodes_[configuring_].feedback_ns = last_sync_ns_;             // its PDOs start again from here
  odometry_.rebase();
  reconfiguring_ = false;
  ++reconfigurations_;
}

void CanopenBase::send_cycle(const JointRates& rates, bool quick_stop, hal::TimeNs now_ns) {
  const double per = config_.counts_per_rad;
  const std::int32_t targets[kJointCount] = {to_counts(rates.right_radps, per),
                                             to_counts(rates.left_radps, per),
                                             to_counts(rates.roll_radps, per)};
  const bool reset_due = now_ns - last_fault_reset_ns_ >= config_.fault_reset_interval_ns;
  bool reset_sent = false;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    DriveNodeStatus& n = nodes_[j];
    std::uint16_t cw;
    if (is_fault(n.state)) {
      // A fault reset now and then, so that a fault that cleared lets the drive come back.
      cw = reset_due ? controlword_towards_enabled(n.state, n.controlword) : kControlDisableVoltage;
      reset_sent = reset_sent || (cw & kControlFaultReset) != 0;
    } else if (quick_stop) {
      const bool moving =
          n.state == DriveState::kOperationEnabled || n.state == DriveState::kQuickStopActive;
      cw = moving ? kControlQuickStop : n.controlword;
    } else {
      cw = controlword_towards_enabled(n.state, n.controlword);
    }
    n.controlword = cw;
    const bool drive = !quick_stop && n.state == DriveState::kOperationEnabled;
    (void)port_->send(rpdo1_frame(n.id, {cw, drive ? targets[j] : 0}));
  }
  if (reset_sent) last_fault_reset_ns_ = now_ns;
  (void)port_->send(sync_frame());
  previous_sync_ns_ = last_sync_ns_;
  last_sync_ns_ = now_ns;
  ++syncs_;
}

hal::ReadResult CanopenBase::read_odometry(hal::Odometry& out) {
  if (phase_ != Phase::kOperational) return hal::ReadResult::kUnavailable;
  const hal::TimeNs now = clock_.now_ns();
  receive_all(now);
  heartbeats_.check(now);
  bool fresh = false;
  if (feedback_complete()) {
    const auto& r = nodes_[0];
    const auto& l = nodes_[1];
    const auto& q = nodes_[2];
    odometry_.add({r.position_actual, l.position_actual, q.position_actual},
                  {r.velocity_actual, l.velocity_actual, q.velocity_actual}, r.feedback_ns);
    fresh_velocity_ = {};
    fresh_position_ = {};
    fresh = true;
  }
  if (rebooted_joint() >= 0 || reconfiguring_) reconfigure(now);
  const BaseStopCause was = cause_;
  cause_ = assess(now);
  if (cause_ == BaseStopCause::kCommandTimeout) {
    // The loop sent nothing: the watchdog stops the drives itself, once a lapse.
    if (was != BaseStopCause::kCommandTimeout) ++watchdog_stops_;
    send_cycle(JointRates{}, true, now);
  }
  if (!odometry_.started()) return hal::ReadResult::kUnavailable;
  out = odometry_.at(now);
  out.sequence = odometry_.samples();
  return fresh ? hal::ReadResult::kNew : hal::ReadResult::kNoNewData;
}

hal::CommandResult CanopenBase::command(const hal::VelocityCommand& cmd) {
  if (phase_ != Phase::kOperational) return hal::CommandResult::kRejected;
  const hal::TimeNs now = clock_.now_ns();
  last_command_ns_ = now;
  if (!cmd.is_stop()) stop_requested_ = false;
  cause_ = assess(now);
  const bool faulted = cause_ != BaseStopCause::kNone && cause_ != BaseStopCause::kStopRequested;
  if (faulted || stop_requested_) {
    send_cycle(JointRates{}, true, now);
    commanded_ = {};
    sent_twist_ = {};
    return cmd.is_stop() ? hal::CommandResult::kSent : hal::CommandResult::kRejected;
  }
  const TwinCasterGeometry& g = config_.geometry;
  // The steer angle now, and then half-way to the next SYNC: the rates held for a cycle give
  // the twist asked for on average over it.
  const double since = hal::ns_to_s(now - odometry_.sample_ns());
  const double phi_now = odometry_.steer_rad() + odometry_.steer_rate_radps() * since;
  const double cycle_s = hal::ns_to_s(config_.cycle_ns);
  const double dv = config_.accel_mps2 * cycle_s;
  const BodyTwist ramped{
      toward(sent_twist_.vx_mps, cmd.vx_mps, dv), toward(sent_twist_.vy_mps, cmd.vy_mps, dv),
      toward(sent_twist_.omega_radps, cmd.wz_radps, config_.yaw_accel_radps2 * cycle_s)};
  const BodyTwist wanted = saturate(g, ramped, phi_now);
  JointRates rates = joint_rates(g, wanted, phi_now);
  const double half_cycle = 0.5 * cycle_s;
  for (int k = 0; k < 2; ++k)
    rates = joint_rates(g, wanted, phi_now + rates.roll_radps * half_cycle);
  const bool ready = all_enabled();
  commanded_ = ready ? rates : JointRates{};
  sent_twist_ = ready ? wanted : BodyTwist{};
  send_cycle(commanded_, false, now);
  if (!ready && !cmd.is_stop()) return hal::CommandResult::kRejected;  // still enabling
  return hal::CommandResult::kSent;
}

hal::CommandResult CanopenBase::stop(hal::TimeNs) {
  if (phase_ != Phase::kOperational) return hal::CommandResult::kRejected;
  stop_requested_ = true;
  last_command_ns_ = clock_.now_ns();
  send_cycle(JointRates{}, true, last_command_ns_);
  commanded_ = {};
  sent_twist_ = {};
  return hal::CommandResult::kSent;
}

std::uint32_t CanopenBase::bus_errors() const {
  if (port_ == nullptr) return 0;
  const CanBusHealth& h = port_->health();
  return h.error_frames + h.send_drops + h.receive_errors + h.malformed;
}

hal::DeviceHealth CanopenBase::health() const {
  hal::DeviceHealth h;
  h.error_count = bus_errors();
  for (const DriveNodeStatus& n : nodes_) {
    h.error_count += n.emcy_count;
    if (n.error_code != 0) h.last_error_code = n.error_code;  // 0x603F, then the EMCY's
    if (n.emcy_code != 0) h.last_error_code = n.emcy_code;
  }
  switch (phase_) {
    case Phase::kFailed:
      h.state = hal::DeviceState::kFault;
      return h;
    case Phase::kOperational:
      break;
    default:
      h.state = hal::DeviceState::kNotStarted;
      return h;
  }
  switch (cause_) {
    case BaseStopCause::kBusOff:
    case BaseStopCause::kHeartbeatLost:
    case BaseStopCause::kNoFeedback:
      h.state = hal::DeviceState::kDisconnected;
      break;
    case BaseStopCause::kNodeRebooted:
    case BaseStopCause::kDriveFault:
    case BaseStopCause::kSdoFailure:
      h.state = hal::DeviceState::kFault;
      break;
    case BaseStopCause::kNone:
    case BaseStopCause::kCommandTimeout:
    case BaseStopCause::kStopRequested:
      h.state = all_enabled() ? hal::DeviceState::kOk : hal::DeviceState::kStale;
      break;
  }
  return h;
}

}  // namespace socnav::drivers::base
