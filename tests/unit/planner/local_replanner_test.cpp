#include "socnav/planner/local_replanner.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/planner/mdp_planner.hpp"
#include "test_grids.hpp"

namespace socnav::planner {
namespace {

class LocalReplannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::uint8_t> cells(30 * 12, 0);
    ASSERT_TRUE(grid_->assign(30, 12, 0.75, 0.0, 0.0, cells));
    ASSERT_TRUE(mdp_->solve(*grid_, {28, 6}, MdpOptions{}));
    ASSERT_TRUE(extract_path(*mdp_, *grid_, {2, 6}, path_));  // straight along row 6
  }
  std::unique_ptr<PlanningGrid> grid_ = std::make_unique<PlanningGrid>();
  std::unique_ptr<MdpPlanner> mdp_ = std::make_unique<MdpPlanner>();
  std::unique_ptr<LocalReplanner> replanner_ = std::make_unique<LocalReplanner>();
  GridPath path_;
  GridPath out_;
};

TEST_F(LocalReplannerTest, GoesRoundAPersonAndRejoinsThePath) {
  // A person two cells ahead of the robot at (4, 6).
  ASSERT_TRUE(grid_->mark_person(6.5 * 0.75, 6.5 * 0.75, 0.3));
  ASSERT_EQ(grid_->occupancy({6, 6}), CellOccupancy::kPerson);
  const hal::alloc::Scope scope;
  ASSERT_TRUE(replanner_->replan(*grid_, path_, 2, 10, out_));
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(out_[0], path_[2]);
  EXPECT_EQ(out_.back(), path_.back());
  for (const GridCell& c : out_) EXPECT_NE(grid_->occupancy(c), CellOccupancy::kPerson);
  // Each step is one of the eight moves, allowed on the grid as it now is.
  for (std::size_t k = 1; k < out_.size(); ++k) {
    const int di = out_[k].i - out_[k - 1].i, dj = out_[k].j - out_[k - 1].j;
    bool found = false;
    for (std::size_t m = 0; m < kMoveCount; ++m) {
      if (kMoves[m].di == di && kMoves[m].dj == dj) {
        found = true;
        EXPECT_TRUE(grid_->move_allowed(out_[k - 1], m));
      }
    }
    EXPECT_TRUE(found);
  }
  // It rejoins inside the 10-cell window, which the grid's edge clips to columns 0 to 9.
  EXPECT_LE(path_[replanner_->stats().rejoin_index].i, 9);
  EXPECT_GT(path_[replanner_->stats().rejoin_index].i, 6);
}

TEST_F(LocalReplannerTest, SaysWhenTheWindowHasNoWayRound) {
  // A wall of people across the corridor, inside the window.
  for (int j = 0; j < 12; ++j) ASSERT_TRUE(grid_->mark_person(6.5 * 0.75, (j + 0.5) * 0.75, 0.3));
  const hal::Status s = replanner_->replan(*grid_, path_, 2, 10, out_);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, hal::ErrorCode::kNotFound);
  EXPECT_FALSE(replanner_->replan(*grid_, path_, 2, 99, out_));  // window too large
}

}  // namespace
}  // namespace socnav::planner
