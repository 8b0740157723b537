#include "socnav/planner/grid_path.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {
namespace {

// An open 6 x 6 m room on 5 cm pixels, planned on 0.5 m cells.
struct OpenRoom {
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();

  OpenRoom() {
    const std::vector<std::uint8_t> states(120 * 120, 0);
    EXPECT_TRUE(map->assign(120, 120, 0.05, -1.0, 2.0, states));
    map->inflate(0.215);
    EXPECT_TRUE(grid->build(*map, 0.5));
  }
};

bool neighbours(GridCell a, GridCell b) {
  return !(a == b) && std::abs(a.i - b.i) <= 1 && std::abs(a.j - b.j) <= 1;
}

TEST(ResamplePath, InTheGridsOwnFrameThePathIsItself) {
  OpenRoom room;
  GridPath path, out;
  for (GridCell c : {GridCell{1, 1}, GridCell{2, 2}, GridCell{3, 2}})
    ASSERT_TRUE(path.try_push_back(c));
  ASSERT_TRUE(resample_path(*room.grid, path, room.grid->frame(), out));
  ASSERT_EQ(out.size(), path.size());
  for (std::size_t k = 0; k < path.size(); ++k) EXPECT_EQ(out[k], path[k]);
}

TEST(ResamplePath, CoarserCellsFollowTheWaypointsOneNeighbourAtATime) {
  OpenRoom room;
  // A diagonal, then east, then north: 0.5 m cells into 0.75 m ones.
  GridPath path, out;
  for (int k = 1; k <= 8; ++k) ASSERT_TRUE(path.try_push_back({k, k}));
  for (int i = 9; i <= 10; ++i) ASSERT_TRUE(path.try_push_back({i, 8}));
  ASSERT_TRUE(path.try_push_back({10, 9}));
  CellFrame social = room.grid->frame();
  social.cell_m = 0.75;
  ASSERT_TRUE(resample_path(*room.grid, path, social, out));
  ASSERT_GE(out.size(), 2u);
  const auto social_cell = [&](GridCell c) {
    return social.cell_at(room.grid->waypoint_x_m(c), room.grid->waypoint_y_m(c));
  };
  EXPECT_EQ(out[0], social_cell(path[0]));
  EXPECT_EQ(out[out.size() - 1], social_cell(path[path.size() - 1]));
  for (std::size_t k = 1; k < out.size(); ++k) {
    EXPECT_TRUE(neighbours(out[k - 1], out[k])) << k;
    if (k > 1) {
      EXPECT_FALSE(neighbours(out[k - 2], out[k]) || out[k - 2] == out[k]) << k;  // no detour
    }
  }
  // The diagonal stays diagonal: 8 fine cells of 0.5 m along it are 5.3 coarse cells of 0.75 m,
  // not twice that in a staircase.
  std::size_t diagonal_moves = 0;
  for (std::size_t k = 1; k < out.size(); ++k) {
    diagonal_moves += out[k].i != out[k - 1].i && out[k].j != out[k - 1].j ? 1 : 0;
  }
  EXPECT_GE(diagonal_moves, 4u);
  EXPECT_LE(out.size(), 9u);
}

TEST(ResamplePath, APathThatDoesNotFitIsAnError) {
  OpenRoom room;
  GridPath path, out;
  // Round the room's 4.5 m square of cells until the capacity is near: in cells of 5 cm, ten
  // times as many, it overflows.
  std::vector<GridCell> loop;
  for (int k = 1; k < 10; ++k) loop.push_back({k, 1});
  for (int k = 1; k < 10; ++k) loop.push_back({10, k});
  for (int k = 10; k > 1; --k) loop.push_back({k, 10});
  for (int k = 10; k > 1; --k) loop.push_back({1, k});
  while (path.size() < kMaxPathCells) ASSERT_TRUE(path.try_push_back(loop[path.size() % 36]));
  CellFrame fine = room.grid->frame();
  fine.cell_m = 0.05;
  EXPECT_FALSE(resample_path(*room.grid, path, fine, out));
}

}  // namespace
}  // namespace socnav::planner
