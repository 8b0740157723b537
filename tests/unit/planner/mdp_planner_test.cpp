#include "socnav/planner/mdp_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <queue>
#include <vector>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/planner/grid_path.hpp"
#include "test_grids.hpp"

namespace socnav::planner {
namespace {

// A textbook Dijkstra from the goal over reversed moves, written independently of the planner.
std::vector<double> reference_costs(const PlanningGrid& grid, GridCell goal) {
  std::vector<double> dist(grid.cell_count(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[grid.index(goal)] = 0.0;
  queue.push({0.0, grid.index(goal)});
  const auto blocked = [&](int i, int j) { return !grid.free({i, j}); };
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > dist[k]) continue;
    const GridCell c = grid.cell_of(k);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const GridCell n{c.i + di, c.j + dj};
        if (!grid.contains(n) || blocked(n.i, n.j)) continue;
        if (di != 0 && dj != 0 && (blocked(c.i, n.j) || blocked(n.i, c.j))) continue;
        const double nd = d + ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[grid.index(n)]) {
          dist[grid.index(n)] = nd;
          queue.push({nd, grid.index(n)});
        }
      }
    }
  }
  return dist;
}

class MdpPlannerTest : public ::testing::Test {
 protected:
  std::unique_ptr<PlanningGrid> grid_ = std::make_unique<PlanningGrid>();
  std::unique_ptr<MdpPlanner> mdp_ = std::make_unique<MdpPlanner>();
};

TEST_F(MdpPlannerTest, CostsEqualDijkstrasOnRandomGrids) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::uint32_t w = 20 + static_cast<std::uint32_t>(seed % 7) * 9;
    const std::uint32_t h = 15 + static_cast<std::uint32_t>(seed % 5) * 11;
    auto cells = testing::random_cells(w, h, 0.1 + 0.05 * static_cast<double>(seed % 5), seed);
    const GridCell goal{static_cast<int>(seed * 7 % w), static_cast<int>(seed * 3 % h)};
    cells[std::size_t(goal.j) * w + goal.i] = 0;
    ASSERT_TRUE(grid_->assign(w, h, 0.75, 0.0, 0.0, cells));
    ASSERT_TRUE(mdp_->solve(*grid_, goal, MdpOptions{}));
    EXPECT_TRUE(mdp_->stats().converged);
    const auto reference = reference_costs(*grid_, goal);
    for (std::uint32_t k = 0; k < grid_->cell_count(); ++k) {
      const GridCell c = grid_->cell_of(k);
      if (std::isinf(reference[k])) {
        ASSERT_FALSE(mdp_->reachable(c)) << "seed " << seed << " cell " << c.i << "," << c.j;
      } else {
        ASSERT_NEAR(mdp_->value(c), reference[k], 1e-9) << "seed " << seed;
      }
    }
  }
}

TEST_F(MdpPlannerTest, ThePolicyDescendsToTheGoal) {
  auto cells = testing::random_cells(60, 40, 0.2, 99);
  cells[0] = 0;
  ASSERT_TRUE(grid_->assign(60, 40, 0.75, 0.0, 0.0, cells));
  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, MdpOptions{}));
  auto path = std::make_unique<GridPath>();
  int checked = 0;
  for (std::uint32_t k = 0; k < grid_->cell_count(); k += 13) {
    const GridCell c = grid_->cell_of(k);
    if (!mdp_->reachable(c) || !grid_->free(c)) continue;
    ASSERT_TRUE(extract_path(*mdp_, *grid_, c, *path));
    EXPECT_EQ(path->back(), (GridCell{0, 0}));
    double cost = 0.0;
    for (std::size_t s = 1; s < path->size(); ++s) {
      const int di = (*path)[s].i - (*path)[s - 1].i, dj = (*path)[s].j - (*path)[s - 1].j;
      cost += (di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0;
    }
    EXPECT_NEAR(cost, mdp_->value(c), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST_F(MdpPlannerTest, NeverCutsACorner) {
  testing::assign_rows(*grid_, {
                                   "...",
                                   ".#.",
                                   "...",
                               });
  ASSERT_TRUE(mdp_->solve(*grid_, {2, 2}, MdpOptions{}));
  // From (1, 0) the diagonal to (2, 1) passes the obstacle's corner: not allowed.
  EXPECT_NEAR(mdp_->value({1, 0}), 1.0 + 2.0, 1e-12);  // E then N, N
  EXPECT_NEAR(mdp_->value({0, 0}), 4.0, 1e-12);
  testing::assign_rows(*grid_, {
                                   "..",
                                   "#.",
                               });
  ASSERT_TRUE(mdp_->solve(*grid_, {1, 1}, MdpOptions{}));
  EXPECT_FALSE(grid_->move_allowed({0, 1}, 7));  // SE from (0,1) to (1,0) grazes (0,0)
  EXPECT_NEAR(mdp_->value({1, 0}), 1.0, 1e-12);
}

TEST_F(MdpPlannerTest, ReportsAnUnreachableGoalAndObstacleEnds) {
  testing::assign_rows(*grid_, {
                                   "..#..",
                                   "..#..",
                                   "..#..",
                               });
  ASSERT_TRUE(mdp_->solve(*grid_, {4, 1}, MdpOptions{}));
  GridPath path;
  const hal::Status unreachable = extract_path(*mdp_, *grid_, {0, 1}, path);
  ASSERT_FALSE(unreachable);
  EXPECT_NE(unreachable.error().message.view().find("no way"), std::string_view::npos);

  const hal::Status goal_in_wall = mdp_->solve(*grid_, {2, 1}, MdpOptions{});
  ASSERT_FALSE(goal_in_wall);
  EXPECT_NE(goal_in_wall.error().message.view().find("obstacle"), std::string_view::npos);

  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, MdpOptions{}));
  const hal::Status start_in_wall = extract_path(*mdp_, *grid_, {2, 2}, path);
  ASSERT_FALSE(start_in_wall);
  EXPECT_NE(start_in_wall.error().message.view().find("obstacle"), std::string_view::npos);
  EXPECT_FALSE(extract_path(*mdp_, *grid_, {9, 9}, path));  // outside
  EXPECT_FALSE(mdp_->solve(*grid_, {-1, 0}, MdpOptions{}));
}

TEST_F(MdpPlannerTest, SlipMakesATrueMdpThatConverges) {
  auto cells = testing::random_cells(40, 30, 0.15, 5);
  cells[0] = 0;
  ASSERT_TRUE(grid_->assign(40, 30, 0.75, 0.0, 0.0, cells));
  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, MdpOptions{}));
  const auto deterministic = reference_costs(*grid_, {0, 0});
  MdpOptions slip;
  slip.slip_probability = 0.2;
  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, slip));
  EXPECT_TRUE(mdp_->stats().converged);
  EXPECT_GT(mdp_->stats().sweeps, 0u);
  EXPECT_LT(mdp_->stats().residual, slip.epsilon);
  int costlier = 0;
  for (std::uint32_t k = 0; k < grid_->cell_count(); ++k) {
    const GridCell c = grid_->cell_of(k);
    if (!mdp_->reachable(c)) continue;
    // Slips cost time near walls, where a slipped move is blocked.
    if (mdp_->value(c) > deterministic[k] + 1e-6) ++costlier;
  }
  EXPECT_GT(costlier, 10);
}

TEST_F(MdpPlannerTest, PeopleCellsAreNotEntered) {
  testing::assign_rows(*grid_, {
                                   ".....",
                                   ".....",
                                   ".....",
                               });
  ASSERT_TRUE(grid_->mark_person(2.5, 1.5, 0.4));  // cell (2, 1)
  EXPECT_EQ(grid_->occupancy({2, 1}), CellOccupancy::kPerson);
  ASSERT_TRUE(mdp_->solve(*grid_, {4, 1}, MdpOptions{}));
  GridPath path;
  ASSERT_TRUE(extract_path(*mdp_, *grid_, {0, 1}, path));
  for (const GridCell& c : path) EXPECT_NE(c, (GridCell{2, 1}));
  grid_->clear_people();
  EXPECT_EQ(grid_->occupancy({2, 1}), CellOccupancy::kFree);
}

TEST_F(MdpPlannerTest, SolvesWithoutTheHeap) {
  auto cells = testing::random_cells(100, 100, 0.2, 8);
  cells[0] = 0;
  ASSERT_TRUE(grid_->assign(100, 100, 0.75, 0.0, 0.0, cells));
  GridPath path;
  const hal::alloc::Scope scope;
  ASSERT_TRUE(grid_->mark_person(30.0, 30.0, 2.0));
  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, MdpOptions{}));
  MdpOptions slip;
  slip.slip_probability = 0.1;
  ASSERT_TRUE(mdp_->solve(*grid_, {0, 0}, slip));
  (void)extract_path(*mdp_, *grid_, {50, 50}, path);
  grid_->clear_people();
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace socnav::planner
