#include "socnav/drivers/base/drive_pdo.hpp"

#include "socnav/drivers/base/can_bytes.hpp"
#include "socnav/drivers/base/canopen_frames.hpp"
#include "socnav/drivers/base/cia402.hpp"

namespace socnav::drivers::base {
namespace {

constexpr std::uint32_t kPdoDisabled = 0x80000000u;  // bit 31 of a PDO's COB-ID
constexpr std::uint8_t kEverySync = 1;               // transmission type

bool is_pdo(const CanFrame& f, std::uint32_t base, std::uint8_t node, std::uint8_t dlc) {
  return node != 0 && f.id == base + node && f.dlc == dlc;
}

CanFrame pdo_frame(std::uint32_t id, std::uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.dlc = dlc;
  return f;
}

// RPDO1 and TPDO1 share a layout: a 16-bit word (control or status), then a 32-bit velocity.
CanFrame word_value_frame(std::uint32_t id, std::uint16_t word, std::int32_t value) {
  CanFrame f = pdo_frame(id, 6);
  put_u16(f, 0, word);
  put_u32(f, 2, static_cast<std::uint32_t>(value));
  return f;
}

std::int32_t signed_at(const CanFrame& f, int at) {
  return static_cast<std::int32_t>(get_u32(f, at));
}

// Appends the writes that map `entries` into the PDO whose communication parameters are at
// `communication` (0x1400.., 0x1800..) and mapping at `mapping` (0x1600.., 0x1A00..).
class SetupList {
 public:
  explicit SetupList(std::span<SdoWrite, kDriveSetupWrites> out) : out_(out) {}

  void add(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) {
    if (count_ < out_.size())
      out_[count_++] = {index, sub, value, size};
    else
      overflowed_ = true;
  }

  void check(std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
    if (count_ < out_.size())
      out_[count_++] = {index, sub, value, 0, true};
    else
      overflowed_ = true;
  }

  void map_pdo(std::uint16_t communication, std::uint16_t mapping, std::uint32_t cob_id,
               std::span<const std::uint32_t> entries) {
    add(communication, 1, kPdoDisabled | cob_id, 4);
    add(communication, 2, kEverySync, 1);
    add(mapping, 0, 0, 1);
    for (std::size_t k = 0; k < entries.size(); ++k)
      add(mapping, static_cast<std::uint8_t>(k + 1), entries[k], 4);
    add(mapping, 0, static_cast<std::uint32_t>(entries.size()), 1);
    add(communication, 1, cob_id, 4);
  }

  // Nothing when the set-up did not fit: a drive half set up must not be started.
  std::span<const SdoWrite> written() const {
    return overflowed_ ? std::span<const SdoWrite>{} : out_.first(count_);
  }

 private:
  std::span<SdoWrite, kDriveSetupWrites> out_;
  std::size_t count_ = 0;
  bool overflowed_ = false;
};

}  // namespace

CanFrame rpdo1_frame(std::uint8_t node, const DriveCommand& command) {
  return word_value_frame(kRpdo1Base + node, command.controlword, command.target_velocity);
}

std::optional<DriveCommand> decode_rpdo1(const CanFrame& f, std::uint8_t node) {
  if (!is_pdo(f, kRpdo1Base, node, 6)) return std::nullopt;
  return DriveCommand{get_u16(f, 0), signed_at(f, 2)};
}

CanFrame tpdo1_frame(std::uint8_t node, const DriveFeedback& feedback) {
  return word_value_frame(kTpdo1Base + node, feedback.statusword, feedback.velocity_actual);
}

std::optional<DriveFeedback> decode_tpdo1(const CanFrame& f, std::uint8_t node) {
  if (!is_pdo(f, kTpdo1Base, node, 6)) return std::nullopt;
  return DriveFeedback{get_u16(f, 0), signed_at(f, 2)};
}

CanFrame tpdo2_frame(std::uint8_t node, const DrivePosition& position) {
  CanFrame f = pdo_frame(kTpdo2Base + node, 6);
  put_u32(f, 0, static_cast<std::uint32_t>(position.position_actual));
  put_u16(f, 4, position.error_code);
  return f;
}

std::optional<DrivePosition> decode_tpdo2(const CanFrame& f, std::uint8_t node) {
  if (!is_pdo(f, kTpdo2Base, node, 6)) return std::nullopt;
  return DrivePosition{signed_at(f, 0), get_u16(f, 4)};
}

std::span<const SdoWrite> drive_setup(std::uint8_t node, const DriveSettings& s,
                                      std::span<SdoWrite, kDriveSetupWrites> out) {
  SetupList list(out);
  list.add(0x1017, 0, s.heartbeat_ms, 2);
  const std::uint32_t rpdo1[] = {pdo_mapping_entry(kObjectControlword, 0, 16),
                                 pdo_mapping_entry(kObjectTargetVelocity, 0, 32)};
  list.map_pdo(0x1400, 0x1600, kRpdo1Base + node, rpdo1);
  const std::uint32_t tpdo1[] = {pdo_mapping_entry(kObjectStatusword, 0, 16),
                                 pdo_mapping_entry(kObjectVelocityActual, 0, 32)};
  list.map_pdo(0x1800, 0x1A00, kTpdo1Base + node, tpdo1);
  const std::uint32_t tpdo2[] = {pdo_mapping_entry(kObjectPositionActual, 0, 32),
                                 pdo_mapping_entry(kObjectErrorCode, 0, 16)};
  list.map_pdo(0x1801, 0x1A01, kTpdo2Base + node, tpdo2);
  list.add(kObjectModesOfOperation, 0, static_cast<std::uint8_t>(s.mode), 1);
  list.add(kObjectAcceleration, 0, s.acceleration, 4);
  list.add(kObjectDeceleration, 0, s.deceleration, 4);
  list.add(kObjectQuickStopDeceleration, 0, s.quick_stop_deceleration, 4);
  // Some drives take a while to switch modes: by now the display must show it.
  list.check(kObjectModesDisplay, 0, static_cast<std::uint8_t>(s.mode));
  return list.written();
}

}  // namespace socnav::drivers::base
