#include "socnav/planner/free_space_regions.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "socnav/planner/navigation.hpp"

namespace socnav::planner {
namespace {

// Two rooms of 2.5 x 2 m on 5 cm pixels, the wall between them (x = 2.5 to 2.6 m) opened by a
// gap of `gap_pixels` in its middle.
std::vector<std::uint8_t> two_rooms(std::uint32_t gap_pixels) {
  constexpr std::uint32_t kW = 102, kH = 40;
  std::vector<std::uint8_t> states(kW * kH, 0);
  for (std::uint32_t j = 0; j < kH; ++j) {
    const bool in_gap = j >= (kH - gap_pixels) / 2 && j < (kH - gap_pixels) / 2 + gap_pixels;
    if (in_gap) continue;
    states[j * kW + 50] = states[j * kW + 51] = 1;
  }
  return states;
}

Separation separation_with_gap(std::uint32_t gap_pixels) {
  auto map = std::make_unique<ObstacleMap>();
  EXPECT_TRUE(map->assign(102, 40, 0.05, 0.0, 0.0, two_rooms(gap_pixels)));
  map->inflate(0.215);
  FreeSpaceRegions regions;
  regions.label(*map);
  EXPECT_EQ(regions.separation(1.0, 1.0, 1.2, 0.8), Separation::kJoined);  // one room
  return regions.separation(1.0, 1.0, 4.0, 1.0);
}

TEST(FreeSpaceRegions, SaysWhetherAWallAGapTooNarrowOrNothingSeparatesTwoPoints) {
  EXPECT_EQ(separation_with_gap(0), Separation::kDisconnected);
  EXPECT_EQ(separation_with_gap(6), Separation::kNarrow);   // 0.3 m: the base is 0.43 m wide
  EXPECT_EQ(separation_with_gap(20), Separation::kJoined);  // 1 m
}

TEST(FreeSpaceRegions, APointInAnObstacleOrOffTheMapIsDisconnected) {
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(102, 40, 0.05, 0.0, 0.0, two_rooms(20)));
  map->inflate(0.215);
  FreeSpaceRegions regions;
  regions.label(*map);
  EXPECT_EQ(regions.separation(1.0, 1.0, 20.0, 1.0), Separation::kDisconnected);
  EXPECT_EQ(regions.separation(-3.0, 1.0, 1.0, 1.0), Separation::kDisconnected);
}

TEST(FreeSpaceRegions, AnUnreachableGoalIsNamedInMetresWithItsCause) {
  auto nav = std::make_unique<Navigation>();
  NavigationOptions options;
  options.map.planning_resolution_m = 0.5;
  nav->configure(options);
  ASSERT_TRUE(nav->set_map(102, 40, 0.05, 0.0, 0.0, two_rooms(6)));
  const hal::Status narrow = nav->check_goal(4.0, 1.0, 1.0, 1.0);
  ASSERT_FALSE(narrow);
  const std::string message(narrow.error().message.view());
  EXPECT_NE(message.find("the goal (4.00, 1.00) m cannot be reached from the robot at (1.00, "
                         "1.00) m: free space joins them, but through a passage narrower than "
                         "the robot"),
            std::string::npos)
      << message;
  ASSERT_TRUE(nav->set_map(102, 40, 0.05, 0.0, 0.0, two_rooms(0)));
  const hal::Status walled = nav->check_goal(4.0, 1.0, 1.0, 1.0);
  ASSERT_FALSE(walled);
  EXPECT_NE(std::string(walled.error().message.view()).find("no free space joins them"),
            std::string::npos);
}

}  // namespace
}  // namespace socnav::planner
