#include "socnav/firmware/map_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace socnav::firmware {
namespace {

hal::Odometry odometry(double x, double y, double yaw) {
  hal::Odometry o;
  o.x_m = x;
  o.y_m = y;
  o.yaw_rad = yaw;
  o.vx_mps = 0.2f;
  return o;
}

TEST(MapFrame, CarriesOdometryFromTheAnchor) {
  MapFrame frame;
  EXPECT_FALSE(frame.anchored());
  // The robot stands at (5, 2) facing north while its odometry says (1, 1) facing east.
  frame.anchor({5.0, 2.0, std::numbers::pi / 2}, odometry(1.0, 1.0, 0.0),
               PoseSource::kConfiguration);
  EXPECT_TRUE(frame.anchored());
  EXPECT_EQ(frame.source(), PoseSource::kConfiguration);
  const hal::Odometry at_anchor = frame.to_map(odometry(1.0, 1.0, 0.0));
  EXPECT_NEAR(at_anchor.x_m, 5.0, 1e-12);
  EXPECT_NEAR(at_anchor.y_m, 2.0, 1e-12);
  EXPECT_NEAR(at_anchor.yaw_rad, std::numbers::pi / 2, 1e-12);
  // One metre ahead by odometry (east) is one metre north on the map; velocities stay.
  const hal::Odometry ahead = frame.to_map(odometry(2.0, 1.0, 0.0));
  EXPECT_NEAR(ahead.x_m, 5.0, 1e-12);
  EXPECT_NEAR(ahead.y_m, 3.0, 1e-12);
  EXPECT_FLOAT_EQ(ahead.vx_mps, 0.2f);
}

TEST(MapFrame, AnIdentityAnchorChangesNoBit) {
  // The simulator anchors at the start its odometry reads: the stages see the same numbers.
  MapFrame frame;
  const hal::Odometry start = odometry(0.375, 1.125, -0.3);
  frame.anchor({start.x_m, start.y_m, start.yaw_rad}, start, PoseSource::kConfiguration);
  const hal::Odometry later = odometry(3.1415926, -2.7182818, 2.5);
  const hal::Odometry mapped = frame.to_map(later);
  EXPECT_EQ(mapped.x_m, later.x_m);
  EXPECT_EQ(mapped.y_m, later.y_m);
  EXPECT_EQ(mapped.yaw_rad, later.yaw_rad);
}

TEST(MapFrame, EachAnchorIsANewVersion) {
  MapFrame frame;
  const std::uint32_t v0 = frame.version();
  frame.anchor({}, odometry(0, 0, 0), PoseSource::kConfiguration);
  frame.anchor({1, 1, 0}, odometry(0, 0, 0), PoseSource::kCommand);
  EXPECT_EQ(frame.version(), v0 + 2);
  EXPECT_EQ(frame.source(), PoseSource::kCommand);
}

}  // namespace
}  // namespace socnav::firmware
