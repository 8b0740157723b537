#pragma once
// The CiA 402 drive profile's power state machine, as the master sees it: the state a
// statusword (0x6041) reports, and the controlword (0x6040) that moves a drive one transition on
// towards operation enabled. A fault is reset by a rising edge of controlword bit 7, so the word
// before it matters.
#include <cstdint>

namespace socnav::drivers::base {

enum class DriveState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};

inline constexpr std::uint16_t kControlShutdown = 0x06;
inline constexpr std::uint16_t kControlSwitchOn = 0x07;
inline constexpr std::uint16_t kControlEnableOperation = 0x0F;
inline constexpr std::uint16_t kControlQuickStop = 0x02;
inline constexpr std::uint16_t kControlDisableVoltage = 0x00;
inline constexpr std::uint16_t kControlFaultReset = 0x80;

inline constexpr std::uint16_t kObjectControlword = 0x6040;
inline constexpr std::uint16_t kObjectStatusword = 0x6041;
inline constexpr std::uint16_t kObjectErrorCode = 0x603F;
inline constexpr std::uint16_t kObjectModesOfOperation = 0x6060;
inline constexpr std::uint16_t kObjectModesDisplay = 0x6061;
inline constexpr std::uint16_t kObjectPositionActual = 0x6064;
inline constexpr std::uint16_t kObjectVelocityActual = 0x606C;
inline constexpr std::uint16_t kObjectAcceleration = 0x6083;
inline constexpr std::uint16_t kObjectDeceleration = 0x6084;
inline constexpr std::uint16_t kObjectQuickStopDeceleration = 0x6085;
inline constexpr std::uint16_t kObjectTargetVelocity = 0x60FF;

inline constexpr std::int8_t kModeProfileVelocity = 3;
inline constexpr std::int8_t kModeCyclicSynchronousVelocity = 9;

DriveState drive_state(std::uint16_t statusword);
const char* to_string(DriveState state);

// The controlword for a drive in `state` one step on towards operation enabled (and the one
// that keeps it there), given the controlword sent last.
std::uint16_t controlword_towards_enabled(DriveState state, std::uint16_t last_controlword);

}  // namespace socnav::drivers::base
