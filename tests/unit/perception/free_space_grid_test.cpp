#include "socnav/perception/free_space_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "socnav/perception/laser_people.hpp"

namespace socnav::perception {
namespace {

// One beam straight ahead (+x of the sensor) with its echo at `range_m`.
std::unique_ptr<hal::LidarScan> one_beam(float range_m) {
  auto scan = std::make_unique<hal::LidarScan>();
  scan->beam_count = 1;
  scan->angle_min_rad = 0.0f;
  scan->angle_increment_rad = 0.01f;
  scan->range_min_m = 0.05f;
  scan->range_max_m = 20.0f;
  scan->ranges_m[0] = range_m;
  return scan;
}

TEST(FreeSpaceGrid, ABeamVouchesForTheCellsItCrossedButNotForItsEcho) {
  auto grid = std::make_unique<FreeSpaceGrid>();
  const auto scan = one_beam(3.0f);
  const Pose2 sensor{1.0, 2.0, std::acos(-1.0) / 2.0};  // looking along +y of the frame
  grid->integrate(*scan, sensor);
  grid->integrate(*scan, sensor);
  EXPECT_EQ(grid->free_count(1.05, 3.05), 2);  // halfway along the beam, once a scan
  EXPECT_EQ(grid->free_count(1.05, 4.95), 0);  // the echo's surface
  EXPECT_EQ(grid->free_count(2.05, 3.05), 0);  // beside the beam
  // A beam with no echo says nothing (it may have been absorbed).
  const auto none = one_beam(hal::LidarScan::kNoReturn);
  grid->integrate(*none, Pose2{1.0, 2.0, 0.0});
  EXPECT_EQ(grid->free_count(2.05, 2.05), 0);
}

TEST(FreeSpaceGrid, WhatItSawIsKeptWhenTheSensorMovesOn) {
  auto grid = std::make_unique<FreeSpaceGrid>();
  const auto scan = one_beam(4.0f);
  grid->integrate(*scan, Pose2{0.0, 0.0, 0.0});
  ASSERT_EQ(grid->free_count(2.05, 0.05), 1);
  // 12 m on, past a quarter of the 32 m grid: it moves by whole cells.
  grid->integrate(*scan, Pose2{12.0, 0.0, 0.0});
  EXPECT_EQ(grid->free_count(2.05, 0.05), 1);
  EXPECT_EQ(grid->free_count(14.05, 0.05), 1);
  // Far behind, off the grid: forgotten.
  grid->integrate(*scan, Pose2{40.0, 0.0, 0.0});
  EXPECT_EQ(grid->free_count(2.05, 0.05), 0);
  EXPECT_EQ(grid->free_count(42.05, 0.05), 1);
}

TEST(PersonTracker, StartsTracksOnlyWhereTheLidarSawThroughWhenAskedTo) {
  TrackerConfig config;
  config.birth_min_free_beams = 1;
  config.confirm_hits = 1;
  PersonTracker tracker(config);
  Detection chair{2.0, 0.0, 1.0, 0};  // never seen through
  tracker.step(0, &chair, 1);
  EXPECT_TRUE(tracker.tracks().empty());
  Detection walker{3.0, 0.0, 1.0, 4};  // beams crossed that cell before
  tracker.step(100'000'000, &walker, 1);
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

TEST(PersonTracker, LeighsFreeSpaceTestIsSevenBeamsThroughAnUnknownCell) {
  // Their grid: prior 0.5, each beam through a cell evidence 0.4; free below 0.06 occupied.
  auto occupancy_after = [](std::uint32_t beams) {
    const double log_odds = beams * std::log(0.4 / 0.6);
    return 1.0 / (1.0 + std::exp(-log_odds));
  };
  EXPECT_GT(occupancy_after(kLeighFreeSpaceBeams - 1), 0.06);
  EXPECT_LT(occupancy_after(kLeighFreeSpaceBeams), 0.06);
}

}  // namespace
}  // namespace socnav::perception
