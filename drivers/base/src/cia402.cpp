#include "socnav/drivers/base/cia402.hpp"

namespace socnav::drivers::base {

DriveState drive_state(std::uint16_t sw) {
  // CiA 402's table: some states are told by bits 0-3 and 6 (mask 0x4F), the rest need bit 5,
  // quick stop, as well (mask 0x6F).
  switch (sw & 0x4F) {
    case 0x00:
      return DriveState::kNotReadyToSwitchOn;
    case 0x40:
      return DriveState::kSwitchOnDisabled;
    case 0x0F:
      return DriveState::kFaultReactionActive;
    case 0x08:
      return DriveState::kFault;
    default:
      break;
  }
  switch (sw & 0x6F) {
    case 0x21:
      return DriveState::kReadyToSwitchOn;
    case 0x23:
      return DriveState::kSwitchedOn;
    case 0x27:
      return DriveState::kOperationEnabled;
    case 0x07:
      return DriveState::kQuickStopActive;
    default:
      break;
  }
  // Bit patterns the table leaves out: a fault bit wins, else the drive is not ready.
  return (sw & 0x08) != 0 ? DriveState::kFault : DriveState::kNotReadyToSwitchOn;
}

const char* to_string(DriveState state) {
  switch (state) {
    case DriveState::kNotReadyToSwitchOn:
      return "not ready to switch on";
    case DriveState::kSwitchOnDisabled:
      return "switch on disabled";
    case DriveState::kReadyToSwitchOn:
      return "ready to switch on";
    case DriveState::kSwitchedOn:
      return "switched on";
    case DriveState::kOperationEnabled:
      return "operation enabled";
    case DriveState::kQuickStopActive:
      return "quick stop active";
    case DriveState::kFaultReactionActive:
      return "fault reaction active";
    case DriveState::kFault:
      return "fault";
  }
  return "unknown";
}

std::uint16_t controlword_towards_enabled(DriveState state, std::uint16_t last_controlword) {
  switch (state) {
    case DriveState::kSwitchOnDisabled:
      return kControlShutdown;
    case DriveState::kReadyToSwitchOn:
      return kControlSwitchOn;
    case DriveState::kSwitchedOn:
    case DriveState::kOperationEnabled:
      return kControlEnableOperation;
    case DriveState::kFault:
      // Bit 7 must rise: clear it for a cycle if it was already set.
      return (last_controlword & kControlFaultReset) != 0 ? kControlDisableVoltage
                                                          : kControlFaultReset;
    case DriveState::kQuickStopActive:  // back through switch on disabled
    case DriveState::kNotReadyToSwitchOn:
    case DriveState::kFaultReactionActive:
      return kControlDisableVoltage;
  }
  return kControlDisableVoltage;
}

}  // namespace socnav::drivers::base
