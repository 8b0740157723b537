#include "socnav/planner/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace socnav::planner {
namespace {

// A unicycle driven by the follower at 10 Hz.
struct Robot {
  double x, y, yaw;
  void step(const FollowerCommand& c, double dt) {
    yaw += c.w_radps * dt;
    x += c.v_mps * std::cos(yaw) * dt;
    y += c.v_mps * std::sin(yaw) * dt;
  }
};

TEST(PathFollower, FollowsAnArcAndStopsAtItsEnd) {
  std::vector<std::uint8_t> states(100 * 100, 0);
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(100, 100, 0.1, -5.0, -5.0, states));
  map->inflate(0.2);
  auto path = std::make_unique<SmoothPath>();
  // A quarter circle of radius 2 m.
  for (int k = 0; k <= 100; ++k) {
    const double a = 0.5 * std::numbers::pi * k / 100.0;
    PathPoint p{2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a), a, 2.0 * a};
    ASSERT_TRUE(path->points.try_push_back(p));
  }
  PathFollower follower;
  FollowerOptions options;
  Robot robot{0.0, 0.0, 0.0};
  double worst = 0.0;
  int cycles = 0;
  for (; cycles < 500; ++cycles) {
    const FollowerCommand c = follower.follow(*path, *map, robot.x, robot.y, robot.yaw, options);
    if (c.arrived) break;
    EXPECT_LE(c.v_mps, options.max_speed_mps + 1e-12);
    EXPECT_LE(std::abs(c.w_radps), options.max_yaw_rate_radps + 1e-12);
    robot.step(c, 0.1);
    worst = std::max(worst, std::abs(std::hypot(robot.x, robot.y - 2.0) - 2.0));
  }
  EXPECT_LT(cycles, 500);
  EXPECT_LT(std::hypot(robot.x - 2.0, robot.y - 2.0), options.goal_tolerance_m + 1e-9);
  EXPECT_LT(worst, 0.1);  // stays within 10 cm of the arc
}

TEST(PathFollower, ABaseJustInsideTheInflationDrivesOnAlongItsPath) {
  // A wall from y = 0.6 m up; the inflation (0.2 m and half a pixel's diagonal from the wall's
  // pixel centres at 0.65 m) takes the pixels from 0.4 m up. The path runs along y = 0.41 m, 1 cm
  // inside it, and the base stands on the path: no line from it is clear, yet it drives on.
  std::vector<std::uint8_t> states(100 * 100, 0);
  for (std::uint32_t i = 0; i < 100; ++i) states[56 * 100 + i] = 1;  // the row 0.6 to 0.7 m
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(100, 100, 0.1, -5.0, -5.0, states));
  map->inflate(0.2);
  const double y = 0.41;
  ASSERT_TRUE(map->blocked_at(0.0, y));
  auto path = std::make_unique<SmoothPath>();
  for (int k = 0; k <= 40; ++k) {
    ASSERT_TRUE(path->points.try_push_back(PathPoint{0.05 * k, y, 0.0, 0.05 * k}));
  }
  PathFollower follower;
  // Heading a little off the path, it steers back along an arc (not for a point under itself).
  const FollowerCommand c = follower.follow(*path, *map, 0.0, y, 0.3, FollowerOptions{});
  EXPECT_GT(c.v_mps, 0.1);
  EXPECT_LT(c.w_radps, -0.05);
  EXPECT_GT(c.w_radps, -0.5);
}

TEST(PathFollower, TurnsOnTheSpotWhenThePathIsBehind) {
  std::vector<std::uint8_t> states(100 * 100, 0);
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(100, 100, 0.1, -5.0, -5.0, states));
  auto path = std::make_unique<SmoothPath>();
  for (int k = 0; k <= 20; ++k) {
    ASSERT_TRUE(path->points.try_push_back(PathPoint{-0.1 * k, 0.0, std::numbers::pi, 0.1 * k}));
  }
  PathFollower follower;
  const FollowerCommand c = follower.follow(*path, *map, 0.0, 0.0, 0.0, FollowerOptions{});
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_NE(c.w_radps, 0.0);
}

}  // namespace
}  // namespace socnav::planner
