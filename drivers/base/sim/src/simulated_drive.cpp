#include "socnav/drivers/base/sim/simulated_drive.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/drivers/base/can_bytes.hpp"
#include "socnav/drivers/base/drive_pdo.hpp"

namespace socnav::drivers::base::sim {
namespace {

// CiA 301 abort codes this server gives.
constexpr std::uint32_t kNoObject = 0x06020000;
constexpr std::uint32_t kNoSub = 0x06090011;
constexpr std::uint32_t kReadOnly = 0x06010002;
constexpr std::uint32_t kBadLength = 0x06070010;
constexpr std::uint32_t kBadValue = 0x06090030;
constexpr std::uint32_t kNotMappable = 0x06040041;
constexpr std::uint32_t kPdoTooLong = 0x06040042;
constexpr std::uint32_t kIncompatible = 0x06040043;
constexpr std::uint32_t kDisabled = 0x80000000u;

constexpr std::uint16_t kRemote = 0x0200;          // statusword bit 9: the bus is in control
constexpr std::uint16_t kVoltageEnabled = 0x0010;  // bit 4

// The objects' sizes in bytes (0: no such object).
std::uint8_t size_of(std::uint16_t index) {
  switch (index) {
    case 0x1017:
    case kObjectControlword:
    case kObjectStatusword:
    case kObjectErrorCode:
      return 2;
    case kObjectModesOfOperation:
    case kObjectModesDisplay:
      return 1;
    case kObjectPositionActual:
    case kObjectVelocityActual:
    case kObjectAcceleration:
    case kObjectDeceleration:
    case kObjectQuickStopDeceleration:
    case kObjectTargetVelocity:
      return 4;
    default:
      return 0;
  }
}

double ramp(double value, double target, double rate_per_s, double dt_s) {
  const double step = rate_per_s * dt_s;
  return value < target ? std::min(target, value + step) : std::max(target, value - step);
}

}  // namespace

void SimulatedDrive::power_on(std::uint8_t node, FrameSink& out) {
  // The encoder keeps counting through a reset, and the firmware keeps its refusals.
  const double position = position_;
  const std::uint16_t refused_index = refused_index_, ignored_index = ignored_index_;
  const std::uint32_t refused_code = refused_code_;
  *this = SimulatedDrive{};
  node_ = node;
  position_ = position;
  refuse_writes(refused_index, refused_code);
  ignore_writes(ignored_index);
  nmt_ = NmtState::kPreOperational;
  state_ = DriveState::kSwitchOnDisabled;  // not ready to switch on passes at once
  out.put(heartbeat_frame(node_, NmtState::kBootUp));
}

std::uint16_t SimulatedDrive::statusword() const {
  switch (state_) {
    case DriveState::kNotReadyToSwitchOn:
      return 0x0000;
    case DriveState::kSwitchOnDisabled:
      return 0x0040 | kRemote;
    case DriveState::kReadyToSwitchOn:
      return 0x0021 | kRemote | kVoltageEnabled;
    case DriveState::kSwitchedOn:
      return 0x0023 | kRemote | kVoltageEnabled;
    case DriveState::kOperationEnabled:
      return 0x0027 | kRemote | kVoltageEnabled;
    case DriveState::kQuickStopActive:
      return 0x0007 | kRemote | kVoltageEnabled;
    case DriveState::kFaultReactionActive:
      return 0x000F | kRemote;
    case DriveState::kFault:
      return 0x0008 | kRemote;
  }
  return 0;
}

void SimulatedDrive::receive(const CanFrame& frame, hal::TimeNs now_ns, FrameSink& out) {
  if (nmt_ == NmtState::kBootUp) return;
  if (const std::optional<NmtRequest> nmt = decode_nmt(frame)) {
    if (nmt->node != 0 && nmt->node != node_) return;
    switch (nmt->command) {
      case NmtCommand::kStart:
        nmt_ = NmtState::kOperational;
        break;
      case NmtCommand::kStop:
        nmt_ = NmtState::kStopped;
        break;
      case NmtCommand::kPreOperational:
        nmt_ = NmtState::kPreOperational;
        break;
      case NmtCommand::kResetNode:
      case NmtCommand::kResetCommunication:
        power_on(node_, out);
        break;
    }
    return;
  }
  if (nmt_ == NmtState::kStopped) return;  // only NMT (and heartbeats out) while stopped
  if (const std::optional<SdoRequest> request = decode_sdo_request(frame, node_)) {
    serve_sdo(*request, out);
    return;
  }
  if (nmt_ != NmtState::kOperational) return;
  if (frame.id == kSyncId) {
    on_sync(now_ns, out);
  } else if ((rpdo_.cob_id & kDisabled) == 0 && frame.id == (rpdo_.cob_id & kCanStandardMask)) {
    if (rpdo_.transmission <= 240) {
      pending_rpdo_ = frame;  // synchronous: at the next SYNC
    } else {
      pending_rpdo_ = frame;
      on_sync(now_ns, out);  // asynchronous: at once (no TPDOs without a SYNC, see on_sync)
    }
  }
}

void SimulatedDrive::on_sync(hal::TimeNs now_ns, FrameSink& out) {
  const bool is_sync = !pending_rpdo_ || rpdo_.transmission <= 240;
  if (pending_rpdo_) {
    std::size_t byte = 0;
    for (std::size_t k = 0; k < rpdo_.count; ++k) {
      const std::uint32_t entry = rpdo_.entries[k];
      const std::size_t bytes = (entry & 0xFF) / 8;
      std::uint32_t value = 0;
      for (std::size_t b = 0; b < bytes && byte + b < pending_rpdo_->dlc; ++b)
        value |= static_cast<std::uint32_t>(pending_rpdo_->data[byte + b]) << (8 * b);
      byte += bytes;
      apply_mapped(entry, value);
    }
    pending_rpdo_.reset();
  }
  if (!is_sync) return;
  if (last_sync_ns_ >= 0 && now_ns > last_sync_ns_) sync_period_ns_ = now_ns - last_sync_ns_;
  last_sync_ns_ = now_ns;
  // Cyclic synchronous: the drive interpolates from here to the new target by the next SYNC.
  velocity_at_sync_ = velocity_;
  for (const Pdo& pdo : tpdo_) {
    if ((pdo.cob_id & kDisabled) == 0 && pdo.transmission >= 1 && pdo.transmission <= 240)
      send_tpdo(pdo, out);
  }
}

void SimulatedDrive::send_tpdo(const Pdo& pdo, FrameSink& out) const {
  CanFrame f;
  f.id = pdo.cob_id & kCanStandardMask;
  std::size_t byte = 0;
  for (std::size_t k = 0; k < pdo.count; ++k) {
    const std::optional<std::uint32_t> value = mapped_value(pdo.entries[k]);
    const std::size_t bytes = (pdo.entries[k] & 0xFF) / 8;
    for (std::size_t b = 0; b < bytes && byte < 8; ++b, ++byte)
      f.data[byte] = static_cast<std::uint8_t>(value.value_or(0) >> (8 * b));
  }
  f.dlc = static_cast<std::uint8_t>(byte);
  out.put(f);
}

std::optional<std::uint32_t> SimulatedDrive::mapped_value(std::uint32_t entry) const {
  std::uint8_t size = 0;
  const auto index = static_cast<std::uint16_t>(entry >> 16);
  const auto sub = static_cast<std::uint8_t>(entry >> 8);
  const std::optional<std::uint32_t> value = read(index, sub, size);
  if (!value || size * 8 != (entry & 0xFF)) return std::nullopt;
  return value;
}

void SimulatedDrive::apply_mapped(std::uint32_t entry, std::uint32_t value) {
  const auto index = static_cast<std::uint16_t>(entry >> 16);
  (void)write(index, static_cast<std::uint8_t>(entry >> 8), value);
}

void SimulatedDrive::serve_sdo(const SdoRequest& r, FrameSink& out) {
  if (r.kind == SdoRequest::Kind::kRead) {
    std::uint8_t size = 0;
    const std::optional<std::uint32_t> value = read(r.index, r.sub, size);
    out.put(value ? sdo_read_reply_frame(node_, r.index, r.sub, *value, size)
                  : sdo_abort_frame(node_, r.index, r.sub, kNoObject));
    return;
  }
  std::uint32_t code = 0;
  if (refused_code_ != 0 && r.index == refused_index_) {
    code = refused_code_;
  } else if (ignored_index_ != 0 && r.index == ignored_index_) {
    code = 0;
  } else {
    std::uint8_t size = 0;
    const bool exists = read(r.index, r.sub, size).has_value();
    code = !exists                         ? kNoObject
           : r.size != 0 && r.size != size ? kBadLength
                                           : write(r.index, r.sub, r.value);
  }
  out.put(code == 0 ? sdo_written_frame(node_, r.index, r.sub)
                    : sdo_abort_frame(node_, r.index, r.sub, code));
}

SimulatedDrive::Pdo* SimulatedDrive::communication(std::uint16_t index) {
  if (index == 0x1400) return &rpdo_;
  if (index == 0x1800 || index == 0x1801) return &tpdo_[index - 0x1800];
  return nullptr;
}

SimulatedDrive::Pdo* SimulatedDrive::mapping(std::uint16_t index) {
  if (index == 0x1600) return &rpdo_;
  if (index == 0x1A00 || index == 0x1A01) return &tpdo_[index - 0x1A00];
  return nullptr;
}

std::optional<std::uint32_t> SimulatedDrive::read(std::uint16_t index, std::uint8_t sub,
                                                  std::uint8_t& size) const {
  if (const Pdo* c = const_cast<SimulatedDrive*>(this)->communication(index)) {
    if (sub == 1) return size = 4, c->cob_id;
    if (sub == 2) return size = 1, c->transmission;
    return std::nullopt;
  }
  if (const Pdo* m = const_cast<SimulatedDrive*>(this)->mapping(index)) {
    if (sub == 0) return size = 1, m->count;
    if (sub <= kMaxMapped) return size = 4, m->entries[sub - 1u];
    return std::nullopt;
  }
  size = size_of(index);
  if (size == 0 || sub != 0) return std::nullopt;
  switch (index) {
    case 0x1017:
      return heartbeat_ms_;
    case kObjectControlword:
      return controlword_;
    case kObjectStatusword:
      return statusword();
    case kObjectErrorCode:
      return error_code_;
    case kObjectModesOfOperation:
    case kObjectModesDisplay:
      return static_cast<std::uint8_t>(mode_);
    case kObjectPositionActual:
      // The encoder's count wraps as an i32 does.
      return static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(position_)));
    case kObjectVelocityActual:
      return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(velocity_)));
    case kObjectAcceleration:
      return acceleration_;
    case kObjectDeceleration:
      return deceleration_;
    case kObjectQuickStopDeceleration:
      return quick_stop_deceleration_;
    case kObjectTargetVelocity:
      return static_cast<std::uint32_t>(target_);
    default:
      return std::nullopt;
  }
}

std::uint32_t SimulatedDrive::write_communication(Pdo& pdo, std::uint8_t sub, std::uint32_t value) {
  if (sub == 1) {
    // A valid PDO's COB-ID is changed only through disabling it first.
    if ((pdo.cob_id & kDisabled) == 0 && (value & kDisabled) == 0) return kIncompatible;
    pdo.cob_id = value;
    return 0;
  }
  if (sub == 2) {
    pdo.transmission = static_cast<std::uint8_t>(value);
    return 0;
  }
  return kNoSub;
}

std::uint32_t SimulatedDrive::write_mapping(Pdo& pdo, std::uint8_t sub, std::uint32_t value) {
  if ((pdo.cob_id & kDisabled) == 0) return kIncompatible;  // map a PDO only while disabled
  if (sub == 0) {
    if (value > kMaxMapped) return kBadValue;
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < value; ++k) {
      if (!mapped_value(pdo.entries[k]) && pdo.entries[k] != 0) return kNotMappable;
      bits += pdo.entries[k] & 0xFF;
    }
    if (bits > 64) return kPdoTooLong;
    pdo.count = static_cast<std::uint8_t>(value);
    return 0;
  }
  if (sub > kMaxMapped) return kNoSub;
  if (pdo.count != 0) return kIncompatible;  // entries change only while the count is 0
  if (!mapped_value(value)) return kNotMappable;
  pdo.entries[sub - 1u] = value;
  return 0;
}

std::uint32_t SimulatedDrive::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
  if (Pdo* c = communication(index)) return write_communication(*c, sub, value);
  if (Pdo* m = mapping(index)) return write_mapping(*m, sub, value);
  switch (index) {
    case 0x1017:
      heartbeat_ms_ = static_cast<std::uint16_t>(value);
      next_heartbeat_ns_ = 0;
      return 0;
    case kObjectControlword:
      apply_controlword(static_cast<std::uint16_t>(value));
      return 0;
    case kObjectModesOfOperation: {
      const auto mode = static_cast<std::int8_t>(value);
      if (mode != kModeProfileVelocity && mode != kModeCyclicSynchronousVelocity) return kBadValue;
      mode_ = mode;
      return 0;
    }
    case kObjectAcceleration:
      acceleration_ = value;
      return 0;
    case kObjectDeceleration:
      deceleration_ = value;
      return 0;
    case kObjectQuickStopDeceleration:
      quick_stop_deceleration_ = value;
      return 0;
    case kObjectTargetVelocity:
      target_ = static_cast<std::int32_t>(value);
      return 0;
    default:
      return size_of(index) != 0 ? kReadOnly : kNoObject;
  }
}

void SimulatedDrive::apply_controlword(std::uint16_t cw) {
  const bool reset_edge =
      (cw & kControlFaultReset) != 0 && (controlword_ & kControlFaultReset) == 0;
  controlword_ = cw;
  if (state_ == DriveState::kFault || state_ == DriveState::kFaultReactionActive) {
    if (reset_edge && !fault_active_ && state_ == DriveState::kFault) {
      state_ = DriveState::kSwitchOnDisabled;
      error_code_ = 0;
      reset_emcy_due_ = true;
    }
    return;
  }
  const bool enable_voltage = (cw & 0x02) != 0;
  const bool quick_stop_off = (cw & 0x04) != 0;  // bit 2 low asks for a quick stop
  const bool switch_on = (cw & 0x01) != 0;
  const bool enable = (cw & 0x08) != 0;
  if (!enable_voltage) {
    state_ = DriveState::kSwitchOnDisabled;
    return;
  }
  switch (state_) {
    case DriveState::kSwitchOnDisabled:
      if (quick_stop_off && !switch_on) state_ = DriveState::kReadyToSwitchOn;
      break;
    case DriveState::kReadyToSwitchOn:
      if (!quick_stop_off)
        state_ = DriveState::kSwitchOnDisabled;
      else if (switch_on)
        state_ = enable ? DriveState::kOperationEnabled : DriveState::kSwitchedOn;
      break;
    case DriveState::kSwitchedOn:
      if (!quick_stop_off)
        state_ = DriveState::kSwitchOnDisabled;
      else if (!switch_on)
        state_ = DriveState::kReadyToSwitchOn;
      else if (enable)
        state_ = DriveState::kOperationEnabled;
      break;
    case DriveState::kOperationEnabled:
      if (!quick_stop_off)
        state_ = DriveState::kQuickStopActive;
      else if (!switch_on)
        state_ = DriveState::kReadyToSwitchOn;
      else if (!enable)
        state_ = DriveState::kSwitchedOn;
      break;
    case DriveState::kQuickStopActive:
      // Quick-stop option 6: it stays here, stopped, until enabled again or disabled.
      if (quick_stop_off && switch_on && enable) state_ = DriveState::kOperationEnabled;
      break;
    default:
      break;
  }
}

void SimulatedDrive::raise_fault(std::uint16_t code, FrameSink& out) {
  fault_active_ = true;
  error_code_ = code;
  state_ = DriveState::kFault;  // the reaction (braking) runs in advance()
  Emergency e;
  e.node = node_;
  e.error_code = code;
  e.error_register = 0x01;  // generic error
  if (nmt_ != NmtState::kBootUp) out.put(emergency_frame(e));
}

void SimulatedDrive::tick(hal::TimeNs now_ns, FrameSink& out) {
  if (nmt_ == NmtState::kBootUp) return;
  if (reset_emcy_due_) {
    Emergency e;
    e.node = node_;  // error code 0: the fault is reset
    out.put(emergency_frame(e));
    reset_emcy_due_ = false;
  }
  if (heartbeat_ms_ != 0 && now_ns >= next_heartbeat_ns_) {
    out.put(heartbeat_frame(node_, nmt_));
    next_heartbeat_ns_ = now_ns + hal::ms_to_ns(heartbeat_ms_);
  }
  // Comm loss: an enabled drive whose master went quiet stops itself.
  if (state_ == DriveState::kOperationEnabled && last_sync_ns_ >= 0 &&
      now_ns - last_sync_ns_ > kSyncLossNs) {
    state_ = DriveState::kQuickStopActive;
  }
}

void SimulatedDrive::advance(hal::TimeNs dt_ns) {
  const double dt = hal::ns_to_s(dt_ns);
  if (state_ == DriveState::kOperationEnabled && mode_ != 0) {
    const double target = static_cast<double>(target_);
    const bool speeding_up = std::abs(target) > std::abs(velocity_) && target * velocity_ >= 0.0;
    double rate = speeding_up ? acceleration_ : deceleration_;
    if (mode_ == kModeCyclicSynchronousVelocity && sync_period_ns_ > 0) {
      // Over one SYNC period, within the drive's own ramp limit: joints the master changes
      // together arrive together, so the base keeps the twist's direction.
      rate = std::min(rate, std::abs(target - velocity_at_sync_) / hal::ns_to_s(sync_period_ns_));
    }
    velocity_ = ramp(velocity_, target, rate, dt);
  } else {
    // Quick stop, a fault's brake, or a power stage turned off: down to rest.
    velocity_ = ramp(velocity_, 0.0, quick_stop_deceleration_, dt);
  }
  position_ += velocity_ * dt;
}

}  // namespace socnav::drivers::base::sim
