#include "socnav/sim/run_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace socnav::firmware {
namespace {

// A cycle of a hand-made trace: the robot at (x, 0) moving at v, doing `action`.
TraceCycle at(double t_s, double x_m, double v_mps, TraceAction action) {
  TraceCycle c;
  c.t_s = t_s;
  c.robot_x_m = x_m;
  c.robot_speed_mps = v_mps;
  c.action = action;
  return c;
}

TracePerson person(std::uint16_t id, double x_m, double y_m, bool aware, bool est = false) {
  return {id, x_m, y_m, aware, est, true};
}

MetricsSettings one_second_steps() {
  MetricsSettings s;
  s.step_s = 1.0;
  return s;
}

TEST(RunMetrics, ANobodyRunCountsTimePathAndTheGoal) {
  std::vector<TraceCycle> trace;
  for (int k = 1; k <= 10; ++k)
    trace.push_back(at(0.5 * k, 0.1 * k, 0.2, planner::SocialAction::kGo));
  trace.back().reached_goal = true;
  trace.push_back(at(5.5, 5.0, 0.0, std::nullopt));  // after the goal: not counted
  const RunMetrics m = measure_run(trace, one_second_steps());
  EXPECT_TRUE(m.reached_goal);
  EXPECT_EQ(m.cycles, 10u);
  EXPECT_DOUBLE_EQ(m.time_s, 5.0);
  EXPECT_DOUBLE_EQ(m.time_to_goal_s, 5.0);
  EXPECT_DOUBLE_EQ(m.steps_to_goal, 5.0);
  EXPECT_NEAR(m.path_length_m, 0.9, 1e-12);  // along the trace's poses, from the first
  EXPECT_DOUBLE_EQ(m.wait_time_s, 0.0);
  EXPECT_TRUE(std::isnan(m.min_person_distance_m));
  EXPECT_TRUE(std::isnan(m.closest_unaware_mean_m()));
  EXPECT_DOUBLE_EQ(m.zone_any.seconds[0] + m.zone_any.seconds[1] + m.zone_any.seconds[2], 0.0);
}

TEST(RunMetrics, WaitsZonesAndTheClosestApproachWhileUnaware) {
  std::vector<TraceCycle> trace;
  // 0-1 s: driving, person 0 unaware 3 m ahead, person 1 aware 5 m off (public).
  TraceCycle c = at(1.0, 0.0, 0.2, planner::SocialAction::kGo);
  ASSERT_TRUE(c.people.try_push_back(person(0, 3.0, 0.0, false)));
  ASSERT_TRUE(c.people.try_push_back(person(1, 0.0, 5.0, true, true)));
  trace.push_back(c);
  // 1-2 s: waiting, person 0 now 1.0 m off and unaware: personal zone, a non-aware wait.
  c = at(2.0, 0.0, 0.0, planner::SocialAction::kWait);
  ASSERT_TRUE(c.people.try_push_back(person(0, 1.0, 0.0, false)));
  ASSERT_TRUE(c.people.try_push_back(person(1, 0.0, 5.0, true, true)));
  trace.push_back(c);
  // 2-3 s: person 0 has become aware (the robot not yet) and stands 0.4 m off: intimate; a wait
  // near an aware person the robot did not know was aware. They walk into the robot.
  c = at(3.0, 0.0, 0.0, planner::SocialAction::kWait);
  ASSERT_TRUE(c.people.try_push_back(person(0, 0.4, 0.0, true, false)));
  ASSERT_TRUE(c.people.try_push_back(person(1, 0.0, 5.0, true, true)));
  c.contacts_walker = 1;
  trace.push_back(c);
  // 3-4 s: the robot learns it; person 0 steps back to 2 m: social.
  c = at(4.0, 0.0, 0.0, planner::SocialAction::kWait);
  ASSERT_TRUE(c.people.try_push_back(person(0, 2.0, 0.0, true, true)));
  ASSERT_TRUE(c.people.try_push_back(person(1, 0.0, 5.0, true, true)));
  trace.push_back(c);
  const RunMetrics m = measure_run(trace, one_second_steps());
  EXPECT_FALSE(m.reached_goal);
  EXPECT_TRUE(std::isnan(m.steps_to_goal));
  EXPECT_EQ(m.collisions_walker, 1u);
  EXPECT_EQ(m.collisions_robot, 0u);
  EXPECT_DOUBLE_EQ(m.wait_time_s, 3.0);
  EXPECT_DOUBLE_EQ(m.min_person_distance_m, 0.4);
  EXPECT_EQ(m.wait_non_aware.cycles, 1u);
  EXPECT_DOUBLE_EQ(m.wait_non_aware.mean_m(), 1.0);
  EXPECT_EQ(m.wait_aware.cycles, 2u);
  EXPECT_DOUBLE_EQ(m.wait_aware.mean_m(), 1.2);
  EXPECT_EQ(m.wait_aware_known.cycles, 1u);
  // Zones by the nearest person: social 1 s (3 m), personal 1 s, intimate 1 s, social 1 s.
  EXPECT_DOUBLE_EQ(m.zone_any.seconds[0], 1.0);
  EXPECT_DOUBLE_EQ(m.zone_any.seconds[1], 1.0);
  EXPECT_DOUBLE_EQ(m.zone_any.seconds[2], 2.0);
  // By awareness: the nearest unaware person (person 0, the first two seconds).
  EXPECT_DOUBLE_EQ(m.zone_unaware.seconds[1], 1.0);
  EXPECT_DOUBLE_EQ(m.zone_unaware.seconds[2], 1.0);
  EXPECT_DOUBLE_EQ(m.zone_unaware.seconds[0], 0.0);
  EXPECT_DOUBLE_EQ(m.zone_aware.seconds[0], 1.0);  // person 0 at 0.4 m, aware by then
  // Person 0's closest approach while unaware is 1.0 m; person 1 was never unaware.
  EXPECT_EQ(m.people_unaware, 1u);
  EXPECT_DOUBLE_EQ(m.closest_unaware_mean_m(), 1.0);
  // G: person 1 agrees throughout (4), person 0 agrees while unaware (2) and once learnt (1).
  EXPECT_EQ(m.awareness_person_cycles, 8u);
  EXPECT_EQ(m.awareness_agreements, 7u);
  EXPECT_EQ(m.people_aware, 2u);
  EXPECT_EQ(m.people_aware_learnt, 2u);
  EXPECT_DOUBLE_EQ(m.awareness_delay_sum_s, 1.0);  // person 0: aware at 3 s, learnt at 4 s
}

TEST(RunMetrics, TheMeterFoldsCycleByCycleAsTheWholeTraceDoes) {
  std::vector<TraceCycle> trace;
  for (int k = 1; k <= 30; ++k) {
    TraceCycle c = at(0.1 * k, 0.02 * k, k % 7 == 0 ? 0.0 : 0.2,
                      k % 5 == 0 ? planner::SocialAction::kWait : planner::SocialAction::kGo);
    ASSERT_TRUE(c.people.try_push_back(person(3, 1.0 - 0.03 * k, 0.2, k > 20, k > 24)));
    trace.push_back(c);
  }
  RunMeter meter(one_second_steps());
  for (const TraceCycle& c : trace) meter.add(c);
  const RunMetrics a = meter.result();
  const RunMetrics b = measure_run(trace, one_second_steps());
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_DOUBLE_EQ(a.wait_time_s, b.wait_time_s);
  EXPECT_DOUBLE_EQ(a.closest_unaware_mean_m(), b.closest_unaware_mean_m());
  EXPECT_DOUBLE_EQ(a.wait_aware.sum_m + a.wait_non_aware.sum_m,
                   b.wait_aware.sum_m + b.wait_non_aware.sum_m);
}

TEST(RunMetrics, ProxemicZonesHaveTheirEdges) {
  EXPECT_EQ(proxemic_zone(0.44), ProxemicZone::kIntimate);
  EXPECT_EQ(proxemic_zone(0.45), ProxemicZone::kPersonal);
  EXPECT_EQ(proxemic_zone(1.2), ProxemicZone::kSocial);
  EXPECT_EQ(proxemic_zone(3.6), ProxemicZone::kPublic);
}

}  // namespace
}  // namespace socnav::firmware
