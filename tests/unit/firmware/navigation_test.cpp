#include "socnav/firmware/navigation.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {
namespace {

// An empty 12 x 8 room of 0.75 m cells.
class NavigationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::uint8_t> states(12 * 8, 0);
    ASSERT_TRUE(nav_->set_map(12, 8, 0.75, 0.0, 0.0, states));
    ASSERT_TRUE(nav_->set_goal(10.5 * 0.75, 4.5 * 0.75));
    ASSERT_TRUE(nav_->plan(1.5 * 0.75, 4.5 * 0.75));
  }
  std::unique_ptr<Navigation> nav_ = std::make_unique<Navigation>();
};

TEST_F(NavigationTest, PlansStraightAcrossAnEmptyRoom) {
  EXPECT_EQ(nav_->state(), NavigationState::kFollowing);
  EXPECT_EQ(nav_->grid_path().size(), 10u);
  EXPECT_NEAR(nav_->path().length_m, 9 * 0.75, 1e-9);
}

TEST_F(NavigationTest, AvoidGoesRoundAPersonOnThePathWithoutTheHeap) {
  const PersonPosition person{4.5 * 0.75, 4.5 * 0.75};  // three cells ahead, on the path
  const hal::alloc::Scope scope;
  ASSERT_TRUE(nav_->avoid({&person, 1}, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(nav_->last_avoid_was_local());
  EXPECT_EQ(nav_->state(), NavigationState::kFollowing);
  for (const planner::GridCell& c : nav_->grid_path()) {
    EXPECT_NE(nav_->grid().occupancy(c), planner::CellOccupancy::kPerson);
  }
  // The smoothed path keeps the planner's distance from the person.
  for (const planner::PathPoint& p : nav_->path().points) {
    EXPECT_GT(std::hypot(p.x_m - person.x_m, p.y_m - person.y_m), 0.5);
  }
}

TEST_F(NavigationTest, AvoidFallsBackToTheWholeMapWhenTheWindowHasNoWay) {
  // A room 16 cells tall; people across it at column 6 but for the top three rows, which lie
  // outside the robot's 10 x 10 window.
  std::vector<std::uint8_t> states(12 * 16, 0);
  ASSERT_TRUE(nav_->set_map(12, 16, 0.75, 0.0, 0.0, states));
  ASSERT_TRUE(nav_->set_goal(10.5 * 0.75, 4.5 * 0.75));
  ASSERT_TRUE(nav_->plan(1.5 * 0.75, 4.5 * 0.75));
  std::vector<PersonPosition> wall;
  for (int j = 0; j < 13; ++j) wall.push_back({6.5 * 0.75, (j + 0.5) * 0.75});
  ASSERT_TRUE(nav_->avoid(wall, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_FALSE(nav_->last_avoid_was_local());
  EXPECT_EQ(nav_->state(), NavigationState::kFollowing);
  bool over_the_top = false;
  for (const planner::GridCell& c : nav_->grid_path()) over_the_top = over_the_top || c.j >= 13;
  EXPECT_TRUE(over_the_top);
}

TEST_F(NavigationTest, AvoidWithNoWayRoundKeepsThePath) {
  // People across the whole room: no way to the goal. The robot keeps its path and waits.
  const std::vector<planner::GridCell> before(nav_->grid_path().begin(), nav_->grid_path().end());
  const std::uint32_t version = nav_->path_version();
  std::vector<PersonPosition> wall;
  for (int j = 0; j < 8; ++j) wall.push_back({6.5 * 0.75, (j + 0.5) * 0.75});
  EXPECT_FALSE(nav_->avoid(wall, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_EQ(nav_->state(), NavigationState::kFollowing);
  EXPECT_EQ(nav_->path_version(), version);
  ASSERT_EQ(nav_->grid_path().size(), before.size());
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_EQ(nav_->grid_path()[k], before[k]);
  EXPECT_EQ(nav_->grid().person_cells(), 0u);  // the people layer is not left behind
}

TEST_F(NavigationTest, AGoalInsideAWallIsRefused) {
  std::vector<std::uint8_t> states(12 * 8, 0);
  states[3 * 12 + 5] = 1;
  ASSERT_TRUE(nav_->set_map(12, 8, 0.75, 0.0, 0.0, states));
  const hal::Status s = nav_->set_goal(5.5 * 0.75, 3.5 * 0.75);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.view().find("obstacle"), std::string_view::npos);
  EXPECT_FALSE(nav_->set_goal(50.0, 3.0));  // outside
}

}  // namespace
}  // namespace socnav::firmware
