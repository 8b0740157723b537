#pragma once
// One simulated CiA 402 velocity drive, as a CANopen slave: NMT states with a boot-up message and
// a heartbeat producer (0x1017), an SDO server for the objects it has, PDOs mapped by SDO (any
// mapping of those objects, packed as written), the 402 power state machine, and a motor that
// ramps its velocity with the configured acceleration, deceleration and quick-stop deceleration
// (in cyclic synchronous mode, it reaches each target by the next SYNC, within those).
// Synchronous RPDOs take effect at the next SYNC, after which the TPDOs are sampled and sent.
// It stops by itself when the SYNCs stop (its comm-loss reaction: a quick stop).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "socnav/drivers/base/can_frame.hpp"
#include "socnav/drivers/base/canopen_frames.hpp"
#include "socnav/drivers/base/cia402.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base::sim {

// Where a drive puts the frames it sends.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void put(const CanFrame& frame) = 0;
};

class SimulatedDrive {
 public:
  static constexpr std::size_t kMaxMapped = 4;  // entries per PDO
  static constexpr hal::TimeNs kSyncLossNs = 300 * hal::kNsPerMs;

  // Power on (or a reset node): defaults, boot-up message at once, then pre-operational.
  void power_on(std::uint8_t node, FrameSink& out);
  // A frame on the bus at `now_ns`.
  void receive(const CanFrame& frame, hal::TimeNs now_ns, FrameSink& out);
  // The heartbeat when due, and the comm-loss watch.
  void tick(hal::TimeNs now_ns, FrameSink& out);
  // The motor over `dt_ns`.
  void advance(hal::TimeNs dt_ns);

  // A fault raised inside the drive (over-current, say): it sends EMCY `code` and stops; a
  // fault reset clears it once clear_fault() was called.
  void raise_fault(std::uint16_t code, FrameSink& out);
  void clear_fault() { fault_active_ = false; }
  // The object whose writes are refused, with this abort code (0: none).
  void refuse_writes(std::uint16_t index, std::uint32_t abort_code) {
    refused_index_ = index;
    refused_code_ = abort_code;
  }

  // The object whose writes it acknowledges and drops (a drive that keeps its own mode, say).
  void ignore_writes(std::uint16_t index) { ignored_index_ = index; }

  std::uint8_t node() const { return node_; }
  NmtState nmt() const { return nmt_; }
  DriveState state() const { return state_; }
  std::uint16_t statusword() const;
  double velocity() const { return velocity_; }  // drive units
  double position() const { return position_; }  // drive units, not wrapped
  void set_position(double units) { position_ = units; }

 private:
  struct Pdo {
    std::uint32_t cob_id = 0x80000000u;  // bit 31: disabled
    std::uint8_t transmission = 0xFF;
    std::uint8_t count = 0;
    std::array<std::uint32_t, kMaxMapped> entries{};
  };

  void serve_sdo(const SdoRequest& request, FrameSink& out);
  // 0 when written; else the abort code.
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, std::uint32_t value);
  std::optional<std::uint32_t> read(std::uint16_t index, std::uint8_t sub,
                                    std::uint8_t& size) const;
  // The value of a mappable object, and its width in bits; nothing when it cannot be mapped.
  std::optional<std::uint32_t> mapped_value(std::uint32_t entry) const;
  void apply_mapped(std::uint32_t entry, std::uint32_t value);
  void on_sync(hal::TimeNs now_ns, FrameSink& out);
  void send_tpdo(const Pdo& pdo, FrameSink& out) const;
  void apply_controlword(std::uint16_t cw);
  std::uint32_t write_mapping(Pdo& pdo, std::uint8_t sub, std::uint32_t value);
  std::uint32_t write_communication(Pdo& pdo, std::uint8_t sub, std::uint32_t value);
  Pdo* communication(std::uint16_t index);
  Pdo* mapping(std::uint16_t index);

  std::uint8_t node_ = 0;
  NmtState nmt_ = NmtState::kBootUp;
  DriveState state_ = DriveState::kNotReadyToSwitchOn;
  std::uint16_t heartbeat_ms_ = 0;
  hal::TimeNs next_heartbeat_ns_ = 0;
  hal::TimeNs last_sync_ns_ = -1;
  hal::TimeNs sync_period_ns_ = 0;  // between the last two SYNCs
  double velocity_at_sync_ = 0.0;
  Pdo rpdo_;
  std::array<Pdo, 2> tpdo_{};
  std::optional<CanFrame> pending_rpdo_;
  std::uint16_t controlword_ = 0;
  std::int8_t mode_ = 0;
  std::int32_t target_ = 0;
  std::uint32_t acceleration_ = 1000, deceleration_ = 1000, quick_stop_deceleration_ = 3000;
  double velocity_ = 0.0;
  double position_ = 0.0;
  std::uint16_t error_code_ = 0;
  bool fault_active_ = false;
  bool reset_emcy_due_ = false;
  std::uint16_t refused_index_ = 0;
  std::uint32_t refused_code_ = 0;
  std::uint16_t ignored_index_ = 0;
};

}  // namespace socnav::drivers::base::sim
