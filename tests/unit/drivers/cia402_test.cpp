#include "socnav/drivers/base/cia402.hpp"

#include <gtest/gtest.h>

namespace socnav::drivers::base {
namespace {

TEST(Cia402, StatuswordsGiveTheProfilesStates) {
  EXPECT_EQ(drive_state(0x0000), DriveState::kNotReadyToSwitchOn);
  EXPECT_EQ(drive_state(0x0250), DriveState::kSwitchOnDisabled);  // remote, voltage, disabled
  EXPECT_EQ(drive_state(0x0231), DriveState::kReadyToSwitchOn);
  EXPECT_EQ(drive_state(0x0233), DriveState::kSwitchedOn);
  EXPECT_EQ(drive_state(0x0237), DriveState::kOperationEnabled);
  EXPECT_EQ(drive_state(0x1637), DriveState::kOperationEnabled);  // target reached, mode bits
  EXPECT_EQ(drive_state(0x0217), DriveState::kQuickStopActive);
  EXPECT_EQ(drive_state(0x021F), DriveState::kFaultReactionActive);
  EXPECT_EQ(drive_state(0x0218), DriveState::kFault);
  EXPECT_EQ(drive_state(0x0238), DriveState::kFault);  // fault with quick stop bit set
  EXPECT_STREQ(to_string(DriveState::kOperationEnabled), "operation enabled");
}

TEST(Cia402, ControlwordsWalkADriveUpToOperationEnabled) {
  // The sequence of the bring-up: shutdown, switch on, enable operation, then keep it.
  std::uint16_t cw = 0;
  cw = controlword_towards_enabled(DriveState::kSwitchOnDisabled, cw);
  EXPECT_EQ(cw, 0x06);
  cw = controlword_towards_enabled(DriveState::kReadyToSwitchOn, cw);
  EXPECT_EQ(cw, 0x07);
  cw = controlword_towards_enabled(DriveState::kSwitchedOn, cw);
  EXPECT_EQ(cw, 0x0F);
  EXPECT_EQ(controlword_towards_enabled(DriveState::kOperationEnabled, cw), 0x0F);
  // A quick stop goes back through switch on disabled.
  EXPECT_EQ(controlword_towards_enabled(DriveState::kQuickStopActive, 0x02), 0x00);
}

TEST(Cia402, AFaultIsResetOnARisingEdgeOfBitSeven) {
  EXPECT_EQ(controlword_towards_enabled(DriveState::kFault, 0x0F), 0x80);
  // Still in fault with bit 7 already high: low for a cycle, so that the next one rises.
  EXPECT_EQ(controlword_towards_enabled(DriveState::kFault, 0x80), 0x00);
  EXPECT_EQ(controlword_towards_enabled(DriveState::kFault, 0x00), 0x80);
  EXPECT_EQ(controlword_towards_enabled(DriveState::kFaultReactionActive, 0x0F), 0x00);
}

}  // namespace
}  // namespace socnav::drivers::base
