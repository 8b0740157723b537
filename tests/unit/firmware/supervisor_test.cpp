#include "socnav/firmware/supervisor.hpp"

#include <gtest/gtest.h>

#include "fakes.hpp"

namespace socnav::firmware {
namespace {

using testing::FakeBase;

class SupervisorTest : public ::testing::Test {
 protected:
  SupervisorTest() {
    SupervisorConfig config;
    config.recovery_cycles = 3;
    supervisor_.configure(config);
    supervisor_.reset(0);
    status_.lidar.state = hal::DeviceState::kOk;
    status_.base.state = hal::DeviceState::kOk;
  }
  // One cycle at `now` with fresh lidar and odometry unless told otherwise.
  bool cycle(hal::TimeNs now, bool fresh_scan = true) {
    if (fresh_scan) status_.last_scan_ns = now;
    status_.last_odometry_ns = now;
    return supervisor_.evaluate(status_, now);
  }
  FakeBase base_;
  hal::EventLog events_;
  Supervisor supervisor_{base_, events_};
  SensorStatus status_;
};

constexpr hal::TimeNs kCycle = 100 * hal::kNsPerMs;

TEST_F(SupervisorTest, AllowsMotionWhenAllIsWell) {
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(cycle(i * kCycle));
  EXPECT_EQ(supervisor_.stopped_cycles(), 0u);
}

TEST_F(SupervisorTest, AStaleLidarStopsAndRecoversAfterGoodCycles) {
  EXPECT_TRUE(cycle(1 * kCycle));
  EXPECT_TRUE(cycle(2 * kCycle, false));   // 100 ms old: within the 200 ms timeout
  EXPECT_TRUE(cycle(3 * kCycle, false));   // 200 ms old: still within
  EXPECT_FALSE(cycle(4 * kCycle, false));  // 300 ms old: stop
  EXPECT_TRUE(supervisor_.active(StopReason::kLidarStale));
  EXPECT_FALSE(cycle(5 * kCycle));  // fresh again, but recovery takes 3 good cycles
  EXPECT_FALSE(cycle(6 * kCycle));
  EXPECT_TRUE(cycle(7 * kCycle));
  EXPECT_EQ(supervisor_.stop_count(StopReason::kLidarStale), 1u);
  EXPECT_EQ(supervisor_.stopped_cycles(), 3u);
}

TEST_F(SupervisorTest, NoScanAtAllIsStaleAfterTheTimeout) {
  status_.last_odometry_ns = 0;
  EXPECT_TRUE(supervisor_.evaluate(status_, 100 * hal::kNsPerMs));  // start-up grace
  status_.last_odometry_ns = 300 * hal::kNsPerMs;
  EXPECT_FALSE(supervisor_.evaluate(status_, 300 * hal::kNsPerMs));
  EXPECT_TRUE(supervisor_.active(StopReason::kLidarStale));
}

TEST_F(SupervisorTest, ADeadBaseNodeOrARejectedCommandStops) {
  EXPECT_TRUE(cycle(1 * kCycle));
  status_.base.state = hal::DeviceState::kDisconnected;
  EXPECT_FALSE(cycle(2 * kCycle));
  EXPECT_TRUE(supervisor_.active(StopReason::kBaseFault));
  status_.base.state = hal::DeviceState::kOk;
  supervisor_.on_command_result(hal::CommandResult::kRejected, 2 * kCycle);
  EXPECT_FALSE(cycle(3 * kCycle));
  EXPECT_TRUE(supervisor_.active(StopReason::kCommandRejected));
}

TEST_F(SupervisorTest, TheCameraCountsOnlyWhenRequired) {
  status_.has_camera = true;
  status_.camera.state = hal::DeviceState::kDisconnected;
  EXPECT_TRUE(cycle(1 * kCycle));
  SupervisorConfig config;
  config.camera_required = true;
  supervisor_.configure(config);
  EXPECT_FALSE(cycle(6 * kCycle));  // no frame for 600 ms either
  EXPECT_TRUE(supervisor_.active(StopReason::kCameraFault));
  EXPECT_TRUE(supervisor_.active(StopReason::kCameraStale));
}

TEST_F(SupervisorTest, SaysWhyItStopped) {
  EXPECT_FALSE(cycle(5 * kCycle, false));
  ASSERT_GE(events_.events().size(), 1u);
  EXPECT_NE(events_.events()[0].text.view().find("lidar-stale"), std::string_view::npos);
}

}  // namespace
}  // namespace socnav::firmware
