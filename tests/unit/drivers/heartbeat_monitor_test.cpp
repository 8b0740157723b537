#include "socnav/drivers/base/heartbeat_monitor.hpp"

#include <gtest/gtest.h>

namespace socnav::drivers::base {
namespace {

constexpr hal::TimeNs kMs = hal::kNsPerMs;

TEST(HeartbeatMonitor, ANodeIsAliveWhileItsHeartbeatsComeInTime) {
  HeartbeatMonitor m;
  ASSERT_TRUE(m.watch(1, 300 * kMs, 0));
  ASSERT_TRUE(m.watch(2, 300 * kMs, 0));
  EXPECT_FALSE(m.all_alive());  // not seen yet
  EXPECT_TRUE(m.note(heartbeat_frame(1, NmtState::kBootUp), 10 * kMs));
  EXPECT_TRUE(m.note(heartbeat_frame(2, NmtState::kPreOperational), 20 * kMs));
  EXPECT_FALSE(m.note(heartbeat_frame(3, NmtState::kOperational), 20 * kMs));  // not watched
  EXPECT_FALSE(m.note(sync_frame(), 20 * kMs));
  m.check(300 * kMs);
  EXPECT_TRUE(m.all_alive());
  EXPECT_EQ(m.node(2)->state, NmtState::kPreOperational);
  EXPECT_EQ(m.node(3), nullptr);
}

TEST(HeartbeatMonitor, ALateHeartbeatIsOneMissUntilItComesBack) {
  HeartbeatMonitor m;
  ASSERT_TRUE(m.watch(2, 300 * kMs, 0));
  m.note(heartbeat_frame(2, NmtState::kOperational), 100 * kMs);
  m.check(400 * kMs);  // exactly the timeout: still in time
  EXPECT_FALSE(m.node(2)->silent);
  m.check(401 * kMs);
  m.check(500 * kMs);
  m.check(900 * kMs);
  EXPECT_TRUE(m.node(2)->silent);
  EXPECT_EQ(m.node(2)->misses, 1u);  // one lapse, however often it is checked
  EXPECT_FALSE(m.all_alive());
  m.note(heartbeat_frame(2, NmtState::kOperational), 950 * kMs);
  m.check(960 * kMs);
  EXPECT_TRUE(m.all_alive());
  m.check(2000 * kMs);
  EXPECT_EQ(m.node(2)->misses, 2u);
}

TEST(HeartbeatMonitor, ANodeThatNeverBootsIsSilentAfterItsTimeout) {
  HeartbeatMonitor m;
  ASSERT_TRUE(m.watch(3, 2000 * kMs, 50 * kMs));
  m.check(2050 * kMs);
  EXPECT_FALSE(m.node(3)->silent);
  m.check(2051 * kMs);
  EXPECT_TRUE(m.node(3)->silent);
  EXPECT_FALSE(m.node(3)->seen);
}

TEST(HeartbeatMonitor, ABootUpAfterHeartbeatsIsCountedAsAReboot) {
  HeartbeatMonitor m;
  ASSERT_TRUE(m.watch(1, 300 * kMs, 0));
  m.note(heartbeat_frame(1, NmtState::kBootUp), 0);
  m.note(heartbeat_frame(1, NmtState::kOperational), 100 * kMs);
  EXPECT_EQ(m.node(1)->reboots, 0u);
  m.note(heartbeat_frame(1, NmtState::kBootUp), 200 * kMs);
  EXPECT_EQ(m.node(1)->reboots, 1u);
  EXPECT_EQ(m.node(1)->state, NmtState::kBootUp);
}

TEST(HeartbeatMonitor, BadNodesTimeoutsAndOneNodeTooManyAreRefused) {
  HeartbeatMonitor m;
  EXPECT_EQ(m.watch(0, kMs, 0).error().code, hal::ErrorCode::kInvalidArgument);
  EXPECT_EQ(m.watch(128, kMs, 0).error().code, hal::ErrorCode::kInvalidArgument);
  EXPECT_EQ(m.watch(1, 0, 0).error().code, hal::ErrorCode::kInvalidArgument);
  for (std::uint8_t n = 1; n <= HeartbeatMonitor::kMaxNodes; ++n) ASSERT_TRUE(m.watch(n, kMs, 0));
  ASSERT_TRUE(m.watch(1, 2 * kMs, 0));  // watching again resets, no new slot
  const hal::Status over = m.watch(100, kMs, 0);
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().code, hal::ErrorCode::kCapacity);
  EXPECT_EQ(m.size(), HeartbeatMonitor::kMaxNodes);
}

}  // namespace
}  // namespace socnav::drivers::base
