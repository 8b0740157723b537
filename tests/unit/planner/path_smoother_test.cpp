#include "socnav/planner/path_smoother.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/planner/cubic_spline.hpp"
#include "socnav/planner/mdp_planner.hpp"
#include "test_grids.hpp"

namespace socnav::planner {
namespace {

TEST(ClampedCubicSpline, InterpolatesTheKnotsWithTheGivenEndSlopes) {
  const double t[] = {0.0, 1.0, 2.5, 3.0};
  const double y[] = {1.0, 2.0, 0.0, 4.0};
  ClampedCubicSpline<8> s;
  ASSERT_TRUE(s.fit(t, y, 0.5, -2.0));
  std::size_t hint = 0;
  double d = 0.0;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.evaluate(t[k], hint, d), y[k], 1e-12);
  s.evaluate(0.0, hint, d);
  EXPECT_NEAR(d, 0.5, 1e-12);
  s.evaluate(3.0, hint, d);
  EXPECT_NEAR(d, -2.0, 1e-12);
  // The derivative is continuous at an inner knot.
  double left = 0.0, right = 0.0;
  s.evaluate(1.0 - 1e-7, hint, left);
  s.evaluate(1.0 + 1e-7, hint, right);
  EXPECT_NEAR(left, right, 1e-5);
}

TEST(ClampedCubicSpline, ReproducesAStraightLine) {
  const double t[] = {0.0, 1.0, 2.0, 3.0, 4.0};
  const double y[] = {0.0, 2.0, 4.0, 6.0, 8.0};
  ClampedCubicSpline<8> s;
  ASSERT_TRUE(s.fit(t, y, 2.0, 2.0));
  std::size_t hint = 0;
  double d = 0.0;
  for (double x = 0.0; x <= 4.0; x += 0.13) EXPECT_NEAR(s.evaluate(x, hint, d), 2.0 * x, 1e-12);
}

TEST(ClampedCubicSpline, RefusesBadKnots) {
  ClampedCubicSpline<3> s;
  const double t[] = {0.0, 1.0, 1.0};
  const double y[] = {0.0, 1.0, 2.0};
  EXPECT_FALSE(s.fit(t, y, 0, 0));
  const double t4[] = {0, 1, 2, 3};
  const double y4[] = {0, 1, 2, 3};
  EXPECT_FALSE(s.fit(t4, y4, 0, 0));  // over capacity
}

TEST(PathSmoother, SmoothsAroundACornerWithoutTouchingIt) {
  auto grid_storage = std::make_unique<PlanningGrid>();
  PlanningGrid& grid = *grid_storage;
  std::uint32_t w = 0, h = 0;
  const auto cells = testing::cells_from_rows(
      {
          "......",
          "......",
          "####..",
          "####..",
          "......",
      },
      w, h);
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(w, h, 0.75, 0.0, 0.0, cells));
  map->inflate(0.215);
  ASSERT_TRUE(grid.build(*map, 0.75));
  auto mdp = std::make_unique<MdpPlanner>();
  ASSERT_TRUE(mdp->solve(grid, {0, 4}, MdpOptions{}));
  GridPath path;
  ASSERT_TRUE(extract_path(*mdp, grid, {0, 0}, path));
  auto smoother = std::make_unique<PathSmoother>();
  auto out = std::make_unique<SmoothPath>();
  const hal::alloc::Scope scope;
  ASSERT_TRUE(smoother->smooth(grid, *map, path, SmoothingOptions{}, *out));
  EXPECT_EQ(scope.allocations(), 0u);
  ASSERT_GT(out->points.size(), 10u);
  for (const PathPoint& p : out->points) ASSERT_FALSE(map->blocked_at(p.x_m, p.y_m));
  EXPECT_NEAR(out->points[0].x_m, grid.centre_x_m({0, 0}), 1e-12);
  EXPECT_NEAR(out->points.back().y_m, grid.centre_y_m({0, 4}), 1e-12);
  // Samples are a step apart in the chord-length parameter, so along the curve they are close to
  // a step apart: neither gaps nor bunches.
  for (std::size_t k = 1; k + 1 < out->points.size(); ++k) {
    EXPECT_LE(out->points[k].s_m - out->points[k - 1].s_m, 0.06);
    EXPECT_GE(out->points[k].s_m - out->points[k - 1].s_m, 0.025);
  }
}

TEST(PathSmoother, UsesTheTrueStartAndGoalWhenTheyAreClear) {
  auto grid = std::make_unique<PlanningGrid>();
  std::vector<std::uint8_t> cells(8 * 3, 0);
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(8, 3, 0.75, 0.0, 0.0, cells));
  map->inflate(0.2);
  ASSERT_TRUE(grid->build(*map, 0.75));
  auto mdp = std::make_unique<MdpPlanner>();
  ASSERT_TRUE(mdp->solve(*grid, {7, 1}, MdpOptions{}));
  GridPath path;
  ASSERT_TRUE(extract_path(*mdp, *grid, {0, 1}, path));
  auto smoother = std::make_unique<PathSmoother>();
  auto out = std::make_unique<SmoothPath>();
  const PathEnds ends{0.5, 1.0, 5.7, 1.2};
  ASSERT_TRUE(smoother->smooth(*grid, *map, path, SmoothingOptions{}, *out, &ends));
  EXPECT_NEAR(out->points[0].x_m, 0.5, 1e-12);
  EXPECT_NEAR(out->points.back().x_m, 5.7, 1e-12);
  EXPECT_NEAR(out->points.back().y_m, 1.2, 1e-12);
}

}  // namespace
}  // namespace socnav::planner
