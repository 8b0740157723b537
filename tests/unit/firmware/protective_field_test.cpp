#include "socnav/firmware/protective_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace socnav::firmware {
namespace {

// A 6 m x 6 m room of 5 cm pixels with a wall along its right side (x >= 5 m), the robot at
// (1, 3) facing +x, the lidar at the base's centre; every beam sees nothing unless set.
class ProtectiveFieldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    constexpr std::uint32_t kSide = 120;
    std::vector<std::uint8_t> states(kSide * kSide, 0);
    for (std::uint32_t j = 0; j < kSide; ++j) {
      for (std::uint32_t i = 100; i < kSide; ++i) states[j * kSide + i] = 1;
    }
    ASSERT_TRUE(map_->assign(kSide, kSide, 0.05, 0.0, 0.0, states));
    scan_->beam_count = 1081;
    scan_->angle_min_rad = static_cast<float>(-0.75 * M_PI);
    scan_->angle_increment_rad = static_cast<float>(1.5 * M_PI / 1080.0);
    scan_->range_min_m = 0.02f;
    scan_->range_max_m = 20.0f;
    scan_->ranges_m.fill(hal::LidarScan::kNoReturn);
  }
  // Puts a return on the beam nearest `bearing` at `range` from the sensor.
  void echo(double bearing, double range) {
    const auto beam = static_cast<std::uint32_t>(
        std::lround((bearing - scan_->angle_min_rad) / scan_->angle_increment_rad));
    scan_->ranges_m[beam] = static_cast<float>(range);
  }
  bool blocked(double v_mps, double* nearest = nullptr) {
    return protective_field_blocked(*scan_, {}, pose_, v_mps, 0.0, *map_, config_, nearest);
  }

  std::unique_ptr<planner::ObstacleMap> map_ = std::make_unique<planner::ObstacleMap>();
  std::unique_ptr<hal::LidarScan> scan_ = std::make_unique<hal::LidarScan>();
  perception::Pose2 pose_{1.0, 3.0, 0.0};
  ProtectiveFieldConfig config_;
};

TEST_F(ProtectiveFieldTest, NothingAheadLetsTheBaseGo) {
  EXPECT_FALSE(blocked(0.22));
}

TEST_F(ProtectiveFieldTest, ALegJustAheadStopsTheBase) {
  echo(0.1, 0.35);
  double nearest = 0.0;
  EXPECT_TRUE(blocked(0.22, &nearest));
  EXPECT_NEAR(nearest, 0.35 * std::cos(0.1), 1e-3);
}

TEST_F(ProtectiveFieldTest, TheFieldGrowsWithTheStoppingDistance) {
  // 0.215 + 0.25 = 0.465 m at rest; at 1 m/s with 1 m/s^2 braking another 0.5 m.
  echo(0.0, 0.7);
  EXPECT_FALSE(blocked(0.0));
  EXPECT_TRUE(blocked(1.0));
}

TEST_F(ProtectiveFieldTest, ThingsBesideOrBehindDoNotStopIt) {
  echo(M_PI / 2.0, 0.3);   // beside, outside the base's width plus the margin
  echo(-0.7 * M_PI, 0.3);  // behind
  EXPECT_FALSE(blocked(0.22));
}

TEST_F(ProtectiveFieldTest, TheMapsOwnWallDoesNotStopIt) {
  pose_.x_m = 4.7;  // 0.3 m from the wall
  echo(0.0, 0.3);
  EXPECT_FALSE(blocked(0.22));
  // Unless the base is about to touch it: 0.215 m radius, 0.024 m to stop, 0.03 m margin.
  pose_.x_m = 4.76;
  echo(0.0, 0.24);
  EXPECT_TRUE(blocked(0.22));
  pose_.x_m = 4.7;
  echo(0.0, 0.3);
  echo(0.05, 0.2);  // something the map does not know, in front of the wall
  EXPECT_TRUE(blocked(0.22));
}

TEST_F(ProtectiveFieldTest, TheFieldFollowsTheRobotsHeadingAndTheLidarMount) {
  pose_.yaw_rad = M_PI / 2.0;  // facing +y: "ahead" is up in the world
  const perception::Pose2 mount{0.2, 0.0, 0.0};
  echo(0.0, 0.1);  // 0.3 m ahead of the base's centre
  EXPECT_TRUE(protective_field_blocked(*scan_, mount, pose_, 0.22, 0.0, *map_, config_));
  config_.enabled = false;
  EXPECT_FALSE(protective_field_blocked(*scan_, mount, pose_, 0.22, 0.0, *map_, config_));
}

TEST_F(ProtectiveFieldTest, ASideStepTurnsTheFieldToItsWay) {
  echo(M_PI / 2.0, 0.3);  // beside: no matter going ahead, in the way stepping left
  const auto stepping = [&](double travel_rad) {
    return protective_field_blocked(*scan_, {}, pose_, 0.22, travel_rad, *map_, config_);
  };
  EXPECT_FALSE(stepping(0.0));
  EXPECT_TRUE(stepping(M_PI / 2.0));
  EXPECT_FALSE(stepping(-M_PI / 2.0));
}

}  // namespace
}  // namespace socnav::firmware
