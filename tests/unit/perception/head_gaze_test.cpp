// The camera path on the simulated camera's frames: people found in depth where the laser would
// put them, their heads, eyes and p_gaze, from pixels alone.
#include "socnav/perception/head_gaze.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string_view>

#include "head_scene.hpp"

namespace socnav::perception {
namespace {

using test::p_gaze_at;
using test::Scene;

TEST(DepthPersonFinder, FindsEachPersonWhereTheLaserPointsWithRangeAndBearing) {
  Scene scene(2.5);
  const std::array<PersonProbe, 2> probes{scene.probe(0), scene.probe(1)};
  DepthPersonFinder finder;
  DepthPersonFinder::Boxes boxes;
  finder.find(scene.camera->latest(), 1.0f, probes, boxes);
  ASSERT_EQ(boxes.size(), 2u);
  for (const PersonBox& b : boxes) {
    // The front's depth and half a body behind it: the simulated body is 0.22 m in radius.
    EXPECT_NEAR(b.range_m, probes[b.probe].range_m - 0.07f, 0.1f);
    EXPECT_NEAR(b.bearing_rad, probes[b.probe].bearing_rad, 0.02f);
    EXPECT_GT(b.body.height, b.head.height * 3);
    EXPECT_LT(b.head.width, b.body.width);
  }
}

TEST(DepthPersonFinder, ConfirmsNothingWhereThereIsNoOne) {
  Scene scene(2.5);
  const std::array<PersonProbe, 3> probes{PersonProbe{0.3f, 2.0f}, PersonProbe{0.0f, 6.5f},
                                          PersonProbe{std::nanf(""), 1.0f}};
  DepthPersonFinder finder;
  DepthPersonFinder::Boxes boxes;
  finder.find(scene.camera->latest(), 1.0f, probes, boxes);
  EXPECT_TRUE(boxes.empty());
  EXPECT_EQ(finder.unconfirmed(), 3u);
}

TEST(HeadGaze, TellsTheLookerFromTheOtherFromPixelsWithinThreeMetres) {
  // Nearer than about 1.9 m a level camera 1 m up sees no face: the head is above the image.
  const std::array<double, 2> near = p_gaze_at(1.6);
  EXPECT_EQ(near[0], -1.0);
  EXPECT_EQ(near[1], -1.0);
  for (double d : {2.0, 2.5, 3.0}) {
    const std::array<double, 2> p = p_gaze_at(d);
    EXPECT_EQ(p[0], 1.0) << "the looker at " << d << " m";
    EXPECT_EQ(p[1], 0.0) << "the other at " << d << " m";
  }
}

}  // namespace
}  // namespace socnav::perception
