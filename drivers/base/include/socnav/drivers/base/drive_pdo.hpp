#pragma once
// The process data the base's drives exchange every SYNC, and the SDO writes that set it up.
//   RPDO1 (0x200 + node, master to drive): controlword 0x6040 (u16), target velocity 0x60FF (i32)
//   TPDO1 (0x180 + node, drive to master): statusword 0x6041 (u16), velocity actual 0x606C (i32)
//   TPDO2 (0x280 + node, drive to master): position actual 0x6064 (i32), error code 0x603F (u16)
// All three are synchronous (transmission type 1): a drive takes its RPDO at the next SYNC and
// sends its TPDOs, sampled then, after each SYNC. The mapping goes in by SDO in pre-operational,
// in the order CiA 301 asks: disable the PDO, clear its count, write the entries, set the count,
// enable it.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "socnav/drivers/base/can_frame.hpp"

namespace socnav::drivers::base {

inline constexpr std::uint32_t kTpdo2Base = 0x280;

struct DriveCommand {
  std::uint16_t controlword = 0;
  std::int32_t target_velocity = 0;  // counts per second
};

struct DriveFeedback {
  std::uint16_t statusword = 0;
  std::int32_t velocity_actual = 0;
};

CanFrame rpdo1_frame(std::uint8_t node, const DriveCommand& command);
std::optional<DriveCommand> decode_rpdo1(const CanFrame& frame, std::uint8_t node);
CanFrame tpdo1_frame(std::uint8_t node, const DriveFeedback& feedback);
std::optional<DriveFeedback> decode_tpdo1(const CanFrame& frame, std::uint8_t node);
struct DrivePosition {
  std::int32_t position_actual = 0;
  std::uint16_t error_code = 0;  // 0x603F: the drive's last error, 0 when none
};
CanFrame tpdo2_frame(std::uint8_t node, const DrivePosition& position);
std::optional<DrivePosition> decode_tpdo2(const CanFrame& frame, std::uint8_t node);

// How a drive is set up, in its own units.
struct DriveSettings {
  std::int8_t mode = 9;                       // 0x6060: cyclic synchronous velocity (or 3)
  std::uint16_t heartbeat_ms = 50;            // 0x1017, the drive's heartbeat period
  std::uint32_t acceleration = 0;             // 0x6083, counts per second squared
  std::uint32_t deceleration = 0;             // 0x6084
  std::uint32_t quick_stop_deceleration = 0;  // 0x6085
};

// One expedited SDO download of the set-up, or (`check`) an upload whose value must be `value`.
struct SdoWrite {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;
  std::uint8_t size = 0;  // bytes, 1 to 4
  bool check = false;
};

// The writes that configure `node` as above, in order, ending with a read-back of the mode the
// drive took (0x6061). Fits kDriveSetupWrites; empty if it ever did not.
inline constexpr std::size_t kDriveSetupWrites = 28;
std::span<const SdoWrite> drive_setup(std::uint8_t node, const DriveSettings& settings,
                                      std::span<SdoWrite, kDriveSetupWrites> out);

}  // namespace socnav::drivers::base
