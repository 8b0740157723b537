#include "socnav/hal/sim/sim_base.hpp"

#include <gtest/gtest.h>

#include "socnav/hal/sim/virtual_clock.hpp"

namespace socnav::hal::sim {
namespace {

class SimBaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_.reset(RobotPose{}, RobotLimits{});
    base_.reset(300 * kNsPerMs);
  }
  // Steps 10 ms at a time for `duration`.
  void run_for(TimeNs duration_ns) {
    for (TimeNs t = 0; t < duration_ns; t += 10 * kNsPerMs) {
      base_.apply(clock_.now_ns());
      robot_.accept(robot_.predict(10 * kNsPerMs));
      clock_.advance(10 * kNsPerMs);
    }
  }
  VirtualClock clock_;
  SimRobot robot_;
  SimBase base_{robot_, clock_};
};

TEST_F(SimBaseTest, ClampsToTheHsrSpeed) {
  ASSERT_EQ(base_.command({1.0f, 0.0f, 0.0f, 0}), CommandResult::kSent);
  run_for(290 * kNsPerMs);  // 1 m/s^2 reaches 0.22 m/s in 220 ms; the watchdog trips at 300
  EXPECT_NEAR(robot_.v_mps(), 0.22, 1e-9);
}

TEST_F(SimBaseTest, StopsByItselfWhenCommandsStop) {
  ASSERT_EQ(base_.command({0.2f, 0.0f, 0.0f, 0}), CommandResult::kSent);
  run_for(250 * kNsPerMs);
  EXPECT_GT(robot_.v_mps(), 0.19);
  run_for(500 * kNsPerMs);  // past the 300 ms watchdog, and time to brake
  EXPECT_EQ(robot_.v_mps(), 0.0);
  EXPECT_EQ(base_.watchdog_stops(), 1u);
}

TEST_F(SimBaseTest, ADeadNodeRejectsCommandsAndStops) {
  ASSERT_EQ(base_.command({0.2f, 0.0f, 0.0f, 0}), CommandResult::kSent);
  run_for(200 * kNsPerMs);
  base_.set_dead(true);
  EXPECT_EQ(base_.command({0.2f, 0.0f, 0.0f, 0}), CommandResult::kRejected);
  EXPECT_EQ(base_.health().state, DeviceState::kDisconnected);
  Odometry odom;
  EXPECT_EQ(base_.read_odometry(odom), ReadResult::kUnavailable);
  run_for(300 * kNsPerMs);
  EXPECT_EQ(robot_.v_mps(), 0.0);
}

}  // namespace
}  // namespace socnav::hal::sim
