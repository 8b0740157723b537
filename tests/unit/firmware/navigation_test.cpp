#include "socnav/planner/navigation.hpp"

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
  std::unique_ptr<planner::Navigation> nav_ = std::make_unique<planner::Navigation>();
};

TEST_F(NavigationTest, PlansStraightAcrossAnEmptyRoom) {
  EXPECT_EQ(nav_->state(), planner::NavigationState::kFollowing);
  EXPECT_EQ(nav_->grid_path().size(), 10u);
  EXPECT_NEAR(nav_->path().length_m, 9 * 0.75, 1e-9);
}

TEST_F(NavigationTest, AvoidGoesRoundAPersonOnThePathWithoutTheHeap) {
  const planner::PersonPosition person{4.5 * 0.75, 4.5 * 0.75};  // three cells ahead, on the path
  const hal::alloc::Scope scope;
  ASSERT_TRUE(nav_->avoid({&person, 1}, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(nav_->last_avoid_was_local());
  EXPECT_EQ(nav_->state(), planner::NavigationState::kFollowing);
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
  std::vector<planner::PersonPosition> wall;
  for (int j = 0; j < 13; ++j) wall.push_back({6.5 * 0.75, (j + 0.5) * 0.75});
  ASSERT_TRUE(nav_->avoid(wall, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_FALSE(nav_->last_avoid_was_local());
  EXPECT_EQ(nav_->state(), planner::NavigationState::kFollowing);
  bool over_the_top = false;
  for (const planner::GridCell& c : nav_->grid_path()) over_the_top = over_the_top || c.j >= 13;
  EXPECT_TRUE(over_the_top);
}

TEST_F(NavigationTest, AvoidWithNoWayRoundKeepsThePath) {
  // People across the whole room: no way to the goal. The robot keeps its path and waits.
  const std::vector<planner::GridCell> before(nav_->grid_path().begin(), nav_->grid_path().end());
  const std::uint32_t version = nav_->path_version();
  std::vector<planner::PersonPosition> wall;
  for (int j = 0; j < 8; ++j) wall.push_back({6.5 * 0.75, (j + 0.5) * 0.75});
  EXPECT_FALSE(nav_->avoid(wall, 1.5 * 0.75, 4.5 * 0.75));
  EXPECT_EQ(nav_->state(), planner::NavigationState::kFollowing);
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

namespace socnav::firmware {
namespace {

// A 12 x 8 room of 0.75 m cells with a wall down column 6: two rooms, no way between them.
class GoalCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::uint8_t> states(12 * 8, 0);
    for (int j = 0; j < 8; ++j) states[static_cast<std::size_t>(j) * 12 + 6] = 1;
    ASSERT_TRUE(nav_->set_map(12, 8, 0.75, 0.0, 0.0, states));
  }
  static double centre(int cell) { return (cell + 0.5) * 0.75; }
  std::unique_ptr<planner::Navigation> nav_ = std::make_unique<planner::Navigation>();
};

TEST_F(GoalCheckTest, AGoalInTheOtherRoomIsUnreachableAndChangesNothing) {
  const hal::Status across = nav_->check_goal(centre(9), centre(4), centre(1), centre(4));
  ASSERT_FALSE(across);
  EXPECT_NE(across.error().message.view().find("cannot be reached"), std::string_view::npos);
  EXPECT_EQ(nav_->state(), planner::NavigationState::kIdle);
  EXPECT_TRUE(nav_->check_goal(centre(4), centre(7), centre(1), centre(4)));
  EXPECT_TRUE(nav_->check_goal(centre(9), centre(0), centre(11), centre(7)));
}

TEST_F(GoalCheckTest, AGoalInAWallOrOffTheMapIsRefusedByName) {
  const hal::Status wall = nav_->check_goal(centre(6), centre(4), centre(1), centre(4));
  ASSERT_FALSE(wall);
  EXPECT_NE(wall.error().message.view().find("obstacle"), std::string_view::npos);
  const hal::Status outside = nav_->check_goal(20.0, 2.0, centre(1), centre(4));
  ASSERT_FALSE(outside);
  EXPECT_NE(outside.error().message.view().find("outside the map"), std::string_view::npos);
}

TEST_F(GoalCheckTest, CancelHoldsAndReportsCancelledUntilTheNextGoal) {
  ASSERT_TRUE(nav_->set_goal(centre(4), centre(4)));
  ASSERT_TRUE(nav_->plan(centre(1), centre(4)));
  EXPECT_EQ(planner::goal_state(nav_->state()), planner::GoalState::kActive);
  nav_->cancel();
  EXPECT_EQ(planner::goal_state(nav_->state()), planner::GoalState::kCancelled);
  EXPECT_FALSE(nav_->plan(centre(1), centre(4)));  // nothing to plan for
  EXPECT_DOUBLE_EQ(nav_->follow(centre(1), centre(4), 0.0).v_mps, 0.0);
  ASSERT_TRUE(nav_->set_goal(centre(2), centre(2)));
  EXPECT_EQ(planner::goal_state(nav_->state()), planner::GoalState::kActive);
}

}  // namespace
}  // namespace socnav::firmware
