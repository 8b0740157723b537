#include "socnav/sim/navigation_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace socnav::firmware {
namespace {

TEST(NavigationSummary, AveragesStepsOverArrivalsAndWaitDistancesPerCycle) {
  std::vector<SimRunResult> runs(3);
  runs[0].reached_goal = true;
  runs[0].steps_to_goal = 14.0;
  runs[0].goal_time_s = 48.0;
  runs[0].wait_aware = {3.0, 2};        // two cycles at 1.5 m
  runs[0].wait_aware_known = {1.5, 1};  // one of them once the robot knew
  runs[0].wait_looking = {3.0, 2};
  runs[1].reached_goal = true;
  runs[1].steps_to_goal = 16.0;
  runs[1].goal_time_s = 55.0;
  runs[1].person_collisions = 1;
  runs[1].wait_non_aware = {9.0,
                            4};  // four cycles at 2.25 m: one of someone looking, not yet aware
  runs[1].wait_looking = {2.25, 1};
  runs[1].wait_not_looking = {6.75, 3};
  runs[2].reached_goal = false;   // not in the steps
  runs[2].wait_aware = {1.8, 1};  // one cycle at 1.8 m
  runs[2].wait_looking = {1.8, 1};
  const NavigationSummary s = summarise(runs);
  EXPECT_EQ(s.runs, 3u);
  EXPECT_EQ(s.reached_goal, 2u);
  EXPECT_EQ(s.collisions, 1u);
  EXPECT_DOUBLE_EQ(s.steps_mean, 15.0);
  EXPECT_NEAR(s.steps_std, std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.wait_distance_aware_mean_m, 4.8 / 3.0);
  EXPECT_DOUBLE_EQ(s.wait_distance_non_aware_mean_m, 2.25);
  EXPECT_DOUBLE_EQ(s.wait_distance_aware_known_mean_m, 1.5);
  EXPECT_DOUBLE_EQ(s.wait_distance_aware_unknown_mean_m, 3.3 / 2.0);
  EXPECT_DOUBLE_EQ(s.wait_distance_looking_mean_m, 7.05 / 4.0);
  EXPECT_DOUBLE_EQ(s.wait_distance_not_looking_mean_m, 2.25);
  // No waiting at all: the figures stay undefined (null in the JSON).
  const NavigationSummary none = summarise(std::vector<SimRunResult>(1));
  EXPECT_TRUE(std::isnan(none.wait_distance_aware_mean_m));
  EXPECT_TRUE(std::isnan(none.wait_distance_aware_unknown_mean_m));
  EXPECT_TRUE(std::isnan(none.wait_distance_looking_mean_m));
}

}  // namespace
}  // namespace socnav::firmware
