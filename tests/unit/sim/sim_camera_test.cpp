#include "socnav/hal/sim/sim_camera.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string_view>

#include "socnav/hal/sim/sim_map.hpp"

namespace socnav::hal::sim {
namespace {

// A room 10 m wide with a wall 5 m ahead of the camera and a pillar.
constexpr std::string_view kRoom[] = {
    "..........", "..........", ".....#....", "..........", "..........",
};

SimPerson person_at(std::uint16_t id, double x, double y, bool looks) {
  PersonSpec spec;
  spec.start = {x, y};
  spec.looks_at_robot = looks;
  SimPerson p;
  p.reset(id, spec, id + 1);
  return p;
}

class SimCameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(map_.assign_ascii(kRoom, 1.0, 0.0, 0.0));
    camera_ = std::make_unique<SimCamera>();
    camera_->reset(CameraModel{}, 1);
    frame_ = std::make_unique<RgbdFrame>();
  }
  static inline SimMap map_;
  std::unique_ptr<SimCamera> camera_;
  std::unique_ptr<RgbdFrame> frame_;
};

TEST_F(SimCameraTest, IntrinsicsAreTheXtionsAt640x480) {
  const CameraIntrinsics k = camera_->intrinsics();
  EXPECT_EQ(k.width_px, 640);
  EXPECT_EQ(k.height_px, 480);
  EXPECT_NEAR(k.fx_px, 320.0 / std::tan(29.0 * std::numbers::pi / 180.0), 0.5);
}

TEST_F(SimCameraTest, CentreDepthIsTheDistanceToThePillar) {
  // Robot at x = 0.5 facing +x along y = 2.5: the pillar's face is at x = 5.
  camera_->render(map_, {}, RobotPose{0.5, 2.5, 0.0}, 0, true);
  ASSERT_EQ(camera_->read_latest(*frame_), ReadResult::kNew);
  const std::uint32_t centre = frame_->pixel_index(320, 239);  // just above the horizon
  EXPECT_NEAR(frame_->depth_mm[centre], 4500, 5);
  // Looking down at the floor: closer than the pillar, farther than 1 m.
  const std::uint16_t floor = frame_->depth_mm[frame_->pixel_index(320, 470)];
  EXPECT_GT(floor, 1000);
  EXPECT_LT(floor, 4500);
  // Far above the pillar: the sky gives no depth.
  EXPECT_EQ(frame_->depth_mm[frame_->pixel_index(320, 0)], RgbdFrame::kNoDepth);
}

TEST_F(SimCameraTest, ListsPeopleInViewButNotBehindWallsOrBehindTheRobot) {
  std::array<SimPerson, 4> people = {
      person_at(0, 3.0, 2.5, true),   // ahead, looking
      person_at(1, 6.5, 2.5, false),  // behind the pillar
      person_at(2, 3.0, 3.8, false),  // ahead, off to the left, inside the field of view
      person_at(3, -2.0, 2.5, true),  // behind the robot
  };
  camera_->render(map_, people, RobotPose{0.5, 2.5, 0.0}, 0, false);
  const auto& seen = camera_->visible_people();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].person_id, 0);
  EXPECT_NEAR(seen[0].range_m, 2.5, 1e-9);
  EXPECT_NEAR(seen[0].bearing_rad, 0.0, 1e-9);
  EXPECT_EQ(seen[0].p_gaze, 1.0);
  EXPECT_EQ(seen[1].person_id, 2);
  EXPECT_GT(seen[1].bearing_rad, 0.0);  // to the left
  EXPECT_EQ(seen[1].p_gaze, 0.0);
}

}  // namespace
}  // namespace socnav::hal::sim
