#include "socnav/planner/obstacle_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "socnav/hal/random.hpp"

namespace socnav::planner {
namespace {

TEST(ObstacleMap, InflationMatchesABruteForceDistance) {
  constexpr std::uint32_t kW = 61, kH = 47;
  constexpr double kRes = 0.05, kRadius = 0.215;
  hal::Random rng(4);
  std::vector<std::uint8_t> states(kW * kH, 0);
  for (auto& s : states) s = rng.bernoulli(0.01) ? 1 : 0;
  states[10 * kW + 10] = 2;  // unknown counts as an obstacle too
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(kW, kH, kRes, 1.0, 2.0, states));
  map->inflate(kRadius);
  const double reach = kRadius / kRes + std::sqrt(2.0) / 2.0;
  for (std::uint32_t j = 0; j < kH; ++j) {
    for (std::uint32_t i = 0; i < kW; ++i) {
      // The outside is an obstacle too: the nearest pixel past the edge.
      double nearest = std::min({i + 1.0, j + 1.0, double(kW - i), double(kH - j)});
      for (std::uint32_t q = 0; q < kW * kH; ++q) {
        if (states[q] == 0) continue;
        nearest = std::min(nearest, std::hypot(double(q % kW) - i, double(q / kW) - j));
      }
      const bool blocked = map->blocked_at(1.0 + (i + 0.5) * kRes, 2.0 + (j + 0.5) * kRes);
      ASSERT_EQ(blocked, nearest <= reach) << i << "," << j;
    }
  }
  EXPECT_TRUE(map->blocked_at(0.5, 2.5));  // outside the map
}

TEST(ObstacleMap, ClearanceIsTheDistanceToTheNearestObstacleOrTheEdge) {
  constexpr std::uint32_t kW = 37, kH = 29;
  constexpr double kRes = 0.1;
  hal::Random rng(9);
  std::vector<std::uint8_t> states(kW * kH, 0);
  for (auto& s : states) s = rng.bernoulli(0.004) ? 1 : 0;
  states[20 * kW + 5] = 2;
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(kW, kH, kRes, 0.0, 0.0, states));
  std::vector<float> clearance;
  map->clearance_m(clearance);
  ASSERT_EQ(clearance.size(), std::size_t{kW} * kH);
  for (std::uint32_t j = 0; j < kH; ++j) {
    for (std::uint32_t i = 0; i < kW; ++i) {
      double nearest = std::min({i + 1.0, j + 1.0, double(kW - i), double(kH - j)});
      for (std::uint32_t q = 0; q < kW * kH; ++q) {
        if (states[q] != 0)
          nearest = std::min(nearest, std::hypot(double(q % kW) - i, double(q / kW) - j));
      }
      ASSERT_NEAR(clearance[j * kW + i], nearest * kRes, 1e-5) << i << "," << j;
    }
  }
}

TEST(ObstacleMap, SpecksAreNotInflatedButStayInTheMap) {
  std::vector<std::uint8_t> states(30 * 20, 0);
  states[10 * 30 + 10] = 1;                                        // a lone pixel
  states[5 * 30 + 20] = states[5 * 30 + 21] = 2;                   // two unknown side by side
  for (std::uint32_t j = 0; j < 20; ++j) states[j * 30 + 29] = 1;  // a wall on the edge
  states[15 * 30 + 28] = 1;  // a pixel on the wall: part of it
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(30, 20, 0.1, 0.0, 0.0, states));
  map->inflate(0.2);
  EXPECT_TRUE(map->blocked_at(1.05, 1.05));
  EXPECT_EQ(map->specks(), 0u);
  map->inflate(0.2, 1);
  EXPECT_FALSE(map->blocked_at(1.05, 1.05));  // the lone pixel is passed
  EXPECT_TRUE(map->blocked_at(2.05, 0.55));   // the pair is larger than one pixel
  EXPECT_EQ(map->specks(), 1u);
  map->inflate(0.2, 4);
  EXPECT_FALSE(map->blocked_at(2.05, 0.55));
  EXPECT_TRUE(map->blocked_at(2.85, 1.55));  // the wall, touching the edge, is never a speck
  EXPECT_EQ(map->specks(), 2u);
  EXPECT_EQ(map->speck_pixels(), 3u);
  EXPECT_EQ(map->state(10, 10), PixelState::kOccupied);  // still in the map's pixels
  EXPECT_TRUE(map->obstacle_near(1.05, 1.05, 0.05));
}

TEST(ObstacleMap, SegmentsAreCheckedAlongTheirLength) {
  std::vector<std::uint8_t> states(20 * 20, 0);
  states[10 * 20 + 10] = 1;
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(20, 20, 0.1, 0.0, 0.0, states));
  map->inflate(0.0);
  EXPECT_FALSE(map->segment_clear(0.05, 1.05, 1.95, 1.05));  // through the obstacle
  EXPECT_TRUE(map->segment_clear(0.05, 0.55, 1.95, 0.55));
}

TEST(ObstacleMap, RejectsMapsBeyondItsCapacity) {
  auto map = std::make_unique<ObstacleMap>();
  std::vector<std::uint8_t> states(4, 0);
  EXPECT_FALSE(map->assign(ObstacleMap::kMaxSide + 1, 1, 0.05, 0, 0, states));
  EXPECT_FALSE(map->assign(2, 2, 0.0, 0, 0, states));
}

}  // namespace
}  // namespace socnav::planner
