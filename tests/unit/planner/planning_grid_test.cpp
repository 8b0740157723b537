#include "socnav/planner/planning_grid.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {
namespace {

// A 0.7 m corridor along x, from y = 0.5 m to 1.2 m, walls above and below, on 5 cm pixels. The
// 0.75 m cells straddle it: the lower row's centres (y = 0.375 m) are in the wall and the upper
// row's (y = 1.125 m) within the robot's radius of it, yet a robot fits along y = 0.85 m.
struct Corridor {
  static constexpr std::uint32_t kW = 120, kH = 40;
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();

  Corridor() {
    std::vector<std::uint8_t> states(kW * kH, 1);
    for (std::uint32_t j = 10; j < 24; ++j) {
      for (std::uint32_t i = 0; i < kW; ++i) states[j * kW + i] = 0;
    }
    EXPECT_TRUE(map->assign(kW, kH, 0.05, 0.0, 0.0, states));
    map->inflate(0.215);
    EXPECT_TRUE(grid->build(*map, 0.75));
  }
};

TEST(PlanningGrid, ACellIsFreeWhereTheRobotCanStandAnywhereInIt) {
  Corridor c;
  ASSERT_EQ(c.grid->height(), 3u);
  EXPECT_TRUE(c.map->blocked_at(c.grid->centre_x_m({3, 1}), c.grid->centre_y_m({3, 1})));
  for (std::int32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(c.grid->occupancy({i, 0}), CellOccupancy::kObstacle) << i;
    EXPECT_EQ(c.grid->occupancy({i, 2}), CellOccupancy::kObstacle) << i;
    ASSERT_TRUE(c.grid->free({i, 1})) << i;
    // The waypoint is where the robot fits, in the corridor's middle (0.85 m) give or take a
    // pixel, and the robot can stand on it.
    EXPECT_NEAR(c.grid->waypoint_y_m({i, 1}), 0.85, 0.051) << i;
    EXPECT_FALSE(c.map->blocked_at(c.grid->waypoint_x_m({i, 1}), c.grid->waypoint_y_m({i, 1})));
  }
  for (std::int32_t i = 0; i + 1 < 8; ++i) {
    EXPECT_TRUE(c.grid->move_allowed({i, 1}, 0)) << i;  // east along the corridor
  }
}

// An empty 3 x 3 m room on 5 cm pixels, in 0.75 m cells.
struct OpenRoom {
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();

  OpenRoom() {
    const std::vector<std::uint8_t> states(60 * 60, 0);
    EXPECT_TRUE(map->assign(60, 60, 0.05, 0.0, 0.0, states));
    map->inflate(0.215);
    EXPECT_TRUE(grid->build(*map, 0.75));
  }
};

TEST(PlanningGrid, InOpenSpaceTheWaypointIsTheCentre) {
  OpenRoom room;
  const PlanningGrid* grid = room.grid.get();
  const GridCell middle{2, 2};
  ASSERT_TRUE(grid->free(middle));
  // The centre (1.875 m) falls between pixel centres: the nearest of them, half a pixel off.
  EXPECT_NEAR(grid->waypoint_x_m(middle), grid->centre_x_m(middle), 0.025 + 1e-6);
  EXPECT_NEAR(grid->waypoint_y_m(middle), grid->centre_y_m(middle), 0.025 + 1e-6);
}

TEST(PlanningGrid, AGridGivenCellByCellPassesThroughItsCentres) {
  const std::vector<std::uint8_t> cells = {0, 0, 0, 0, 1, 0};
  auto grid = std::make_unique<PlanningGrid>();
  ASSERT_TRUE(grid->assign(3, 2, 0.75, 1.0, 2.0, cells));
  EXPECT_DOUBLE_EQ(grid->waypoint_x_m({2, 1}), grid->centre_x_m({2, 1}));
  EXPECT_DOUBLE_EQ(grid->waypoint_y_m({2, 1}), grid->centre_y_m({2, 1}));
}

TEST(PlanningGrid, MovesCostMoreWhereTheRobotHasLittleRoom) {
  Corridor c;  // 0.7 m wide: a tenth of a metre of room beside the robot
  const double along = c.grid->move_cost({3, 1}, 0);
  EXPECT_GT(along, 1.5);
  EXPECT_LT(along, 1.0 + PlanningGrid::kNearObstacleCost);
  OpenRoom room;
  PlanningGrid* open = room.grid.get();
  EXPECT_DOUBLE_EQ(open->move_cost({1, 2}, 0), 1.0);  // into the middle cell: room to spare
  EXPECT_DOUBLE_EQ(open->move_cost({1, 1}, 1), std::numbers::sqrt2);
  const std::vector<std::uint8_t> cells(9, 0);
  ASSERT_TRUE(open->assign(3, 3, 0.75, 0.0, 0.0, cells));
  EXPECT_DOUBLE_EQ(open->move_cost({0, 0}, 0), 1.0);  // the paper's grid: lengths alone
}

TEST(PlanningGrid, CellsFinerThanTheMapsPixelsAreThePixels) {
  // A grid given as 0.75 m pixels (a scenario's rows) asked for 0.5 m cells keeps its own.
  const std::vector<std::uint8_t> states(4 * 3, 0);
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(4, 3, 0.75, 0.0, 0.0, states));
  map->inflate(0.215);
  auto grid = std::make_unique<PlanningGrid>();
  ASSERT_TRUE(grid->build(*map, 0.5));
  EXPECT_DOUBLE_EQ(grid->resolution_m(), 0.75);
  EXPECT_EQ(grid->width(), 4u);
  EXPECT_EQ(grid->height(), 3u);
}

}  // namespace
}  // namespace socnav::planner
