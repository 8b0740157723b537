#include "socnav/hal/sim/sim_lidar.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "socnav/hal/sim/sim_map.hpp"

namespace socnav::hal::sim {
namespace {

constexpr std::string_view kCorridor[] = {
    "##########", "..........", "..........", "..........", "##########",
};

class SimLidarTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(map_.assign_ascii(kCorridor, 1.0, 0.0, 0.0));
    model_.range_noise_sigma_m = 0.0;
    model_.mount_x_m = 0.0;
    lidar_.reset(model_, 1);
  }
  static inline SimMap map_;
  LidarModel model_;
  SimLidar lidar_;
  LidarScan scan_;
};

TEST_F(SimLidarTest, AUst20lxScanHas1081BeamsOver270Degrees) {
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, 0);
  ASSERT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  EXPECT_EQ(scan_.beam_count, 1081u);
  EXPECT_NEAR(scan_.angle_rad(0), -0.75 * std::numbers::pi, 1e-6);
  EXPECT_NEAR(scan_.angle_rad(1080), 0.75 * std::numbers::pi, 1e-5);
  EXPECT_NEAR(scan_.angle_rad(540), 0.0, 1e-6);
}

TEST_F(SimLidarTest, RangesMatchTheGeometry) {
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, 0);
  ASSERT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  // Straight left (+90 deg, beam 900): the wall row at y = 4 is 1.5 m away.
  EXPECT_NEAR(scan_.ranges_m[900], 1.5, 1e-5);
  EXPECT_NEAR(scan_.ranges_m[180], 1.5, 1e-5);  // -90 deg
  // Straight ahead the corridor is open: nothing within range.
  EXPECT_FALSE(scan_.has_return(540));
}

TEST_F(SimLidarTest, LegsShowAsTwoCloseEchoes) {
  PersonSpec spec;
  spec.start = {4.0, 2.5};
  SimPerson person;
  person.reset(0, spec, 3);
  std::array<SimPerson, 1> people = {person};
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, 0);
  ASSERT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  const LidarScan empty = scan_;
  lidar_.render(map_, people, RobotPose{2.0, 2.5, 0.0}, model_.period_ns);
  ASSERT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  int leg_beams = 0;
  for (std::uint32_t b = 0; b < scan_.beam_count; ++b) {
    if (scan_.ranges_m[b] == empty.ranges_m[b]) continue;
    ++leg_beams;
    // The legs stand within the hip width of the body's centre, 2 m ahead.
    EXPECT_GT(scan_.ranges_m[b], 2.0 - SimPerson::kHipHalfWidthM - SimPerson::kLegRadiusM);
    EXPECT_LT(scan_.ranges_m[b], 2.0 + SimPerson::kHipHalfWidthM);
  }
  // Two legs of 12 cm at 2 m, 0.25 deg per beam: a dozen beams each at most.
  EXPECT_GT(leg_beams, 6);
  EXPECT_LT(leg_beams, 40);
}

TEST_F(SimLidarTest, HandsOutEachScanOnceAndReportsFaults) {
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, 0);
  EXPECT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  EXPECT_EQ(lidar_.read_latest(scan_), ReadResult::kNoNewData);
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, model_.period_ns);
  EXPECT_EQ(lidar_.read_latest(scan_), ReadResult::kNew);
  EXPECT_EQ(scan_.sequence, 1u);

  lidar_.set_fault(SensorFault::kStall);
  lidar_.render(map_, {}, RobotPose{2.0, 2.5, 0.0}, 2 * model_.period_ns);
  EXPECT_EQ(lidar_.read_latest(scan_), ReadResult::kNoNewData);
  EXPECT_EQ(lidar_.health().state, DeviceState::kOk);  // a stall is only seen by its age

  lidar_.set_fault(SensorFault::kDisconnect);
  EXPECT_EQ(lidar_.read_latest(scan_), ReadResult::kUnavailable);
  EXPECT_EQ(lidar_.health().state, DeviceState::kDisconnected);
}

}  // namespace
}  // namespace socnav::hal::sim
