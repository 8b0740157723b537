#include "socnav/perception/leg_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

namespace socnav::perception {
namespace {

struct Circle {
  double x, y, r;
};

// A UST-20LX scan of a wall 6 m ahead (or open space) with round legs in front of it.
hal::LidarScan scan_of(std::initializer_list<Circle> legs, bool wall = true) {
  hal::LidarScan scan;
  scan.beam_count = 1081;
  scan.angle_min_rad = static_cast<float>(-135.0 * M_PI / 180.0);
  scan.angle_increment_rad = static_cast<float>(0.25 * M_PI / 180.0);
  scan.range_min_m = 0.02f;
  scan.range_max_m = 20.0f;
  for (std::uint32_t i = 0; i < scan.beam_count; ++i) {
    const double a = scan.angle_rad(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double best = wall && dx > 0.1 ? 6.0 / dx : hal::LidarScan::kNoReturn;
    for (const Circle& c : legs) {
      const double along = c.x * dx + c.y * dy;
      const double off2 = c.x * c.x + c.y * c.y - along * along;
      if (along <= 0 || off2 > c.r * c.r) continue;
      best = std::min(best, along - std::sqrt(c.r * c.r - off2));
    }
    scan.ranges_m[i] =
        best > scan.range_max_m ? hal::LidarScan::kNoReturn : static_cast<float>(best);
  }
  return scan;
}

TEST(LegDetector, FindsLegsApartAndPlacesThePersonBetweenThem) {
  LegDetector detector;
  LegDetection out;
  detector.detect(scan_of({{2.0, 0.15, 0.06}, {2.0, -0.15, 0.06}}), out);
  ASSERT_EQ(out.people.size(), 1u);
  EXPECT_EQ(out.people[0].pattern, LegPattern::kLegsApart);
  EXPECT_NEAR(out.people[0].x_m, 1.97, 0.05);  // the legs' visible fronts
  EXPECT_NEAR(out.people[0].y_m, 0.0, 0.03);
  EXPECT_FLOAT_EQ(out.people[0].confidence, 1.0f);
}

TEST(LegDetector, FindsAForwardStraddle) {
  LegDetector detector;
  LegDetection out;
  // One leg 25 cm behind the other and half hidden by it.
  detector.detect(scan_of({{2.0, 0.0, 0.06}, {2.25, 0.09, 0.06}}), out);
  ASSERT_EQ(out.people.size(), 1u);
  EXPECT_EQ(out.people[0].pattern, LegPattern::kForwardStraddle);
  EXPECT_NEAR(out.people[0].y_m, 0.05, 0.06);
}

TEST(LegDetector, FindsLegsTogetherAsASingleLegAndIgnoresWallsAndWideThings) {
  LegDetector detector;
  LegDetection out;
  detector.detect(scan_of({{3.0, 1.0, 0.12}, {3.0, -1.5, 0.6}}), out);  // legs together, a pillar
  ASSERT_EQ(out.people.size(), 1u);
  EXPECT_EQ(out.people[0].pattern, LegPattern::kSingleLeg);
  EXPECT_NEAR(out.people[0].y_m, 1.0, 0.05);
  EXPECT_LT(out.people[0].confidence, 1.0f);
  detector.detect(scan_of({}), out);  // just the wall
  EXPECT_TRUE(out.people.empty());
}

TEST(LegDetector, SeesTwoPeopleAndNothingBeyondItsRange) {
  LegDetector detector;
  LegDetection out;
  detector.detect(scan_of({{1.5, 1.0, 0.06},
                           {1.5, 0.7, 0.06},
                           {2.5, -1.0, 0.06},
                           {2.5, -1.3, 0.06},
                           {9.0, 0.0, 0.06},
                           {9.0, 0.3, 0.06}},
                          /*wall=*/false),
                  out);
  ASSERT_EQ(out.people.size(), 2u);
  EXPECT_EQ(out.people[0].pattern, LegPattern::kLegsApart);
  EXPECT_EQ(out.people[1].pattern, LegPattern::kLegsApart);
}

TEST(LegDetector, CopesWithAScanOfNoReturnsOrNoise) {
  LegDetector detector;
  LegDetection out;
  hal::LidarScan empty = scan_of({}, false);
  detector.detect(empty, out);
  EXPECT_TRUE(out.people.empty());
  hal::LidarScan noise = scan_of({});
  for (std::uint32_t i = 0; i < noise.beam_count; ++i) noise.ranges_m[i] = 0.5f + (i % 2) * 3.0f;
  detector.detect(noise, out);  // every beam a jump: segments of one beam, none a leg
  EXPECT_TRUE(out.people.empty());
  EXPECT_EQ(out.dropped, 0u);
}

}  // namespace
}  // namespace socnav::perception
