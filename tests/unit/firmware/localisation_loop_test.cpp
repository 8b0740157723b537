// The localiser in the loop, on the simulated world: the robot keeps itself on the map although
// its odometry strays, and a robot that has lost itself stops and takes no goal until it is found.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "../sim/shipped_scenario.hpp"
#include "socnav/sim/sim_session.hpp"

namespace socnav::firmware {
namespace {

Config loop_config() {
  Config config;
  config.planner.social_max_trials = 30;
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  return config;
}

double pose_error_m(const SimSession& session) {
  const hal::Odometry& pose = session.firmware().snapshot().odometry;
  const hal::sim::RobotPose& truth = session.world().robot().pose();
  return std::hypot(pose.x_m - truth.x_m, pose.y_m - truth.y_m);
}

// The paper's map with nobody about, two seconds into the run (the robot on its way).
::testing::AssertionResult drive_off_on_the_empty_paper_map(SimSession& session,
                                                            SimRunResult& result) {
  if (!session.init(loop_config())) return ::testing::AssertionFailure() << "init";
  auto scenario = test::shipped_scenario("empty", 1);
  if (!scenario) return ::testing::AssertionFailure() << "no empty scenario";
  if (!session.begin_run(scenario.value(), 1)) return ::testing::AssertionFailure() << "begin";
  session.start_result(result);
  for (int c = 0; c < 20; ++c) session.run_cycle(result);
  return ::testing::AssertionSuccess();
}

// Wheels that read 1 % long on the right and 1 % short on the left turn the odometry by 4 degrees
// a metre: by the goal it is off by far more than the localiser is.
TEST(LocalisationLoop, TheRobotStaysOnTheMapWhileItsOdometryStrays) {
  auto session = std::make_unique<SimSession>();
  Config config = loop_config();
  config.sim.odometry_right_scale_error = 0.01;
  config.sim.odometry_left_scale_error = -0.01;
  config.sim.odometry_noise = 0.05;
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("paper", 2);
  ASSERT_TRUE(scenario);
  SimRunResult result;
  ASSERT_TRUE(session->run(scenario.value(), 2, 0, result));
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(result.metrics.wall_contacts, 0u);
  EXPECT_EQ(result.metrics.lost_cycles, 0u);
  EXPECT_LT(result.metrics.estimate_error.position_m.percentile(0.95), 0.10);
  EXPECT_LT(result.metrics.estimate_error.heading_deg.percentile(0.95), 3.0);
  EXPECT_GT(result.metrics.odometry_error.position_m.max(), 0.3);
}

TEST(LocalisationLoop, ALostRobotStopsItsBaseAndTakesNoGoalUntilItFindsItselfAgain) {
  auto session = std::make_unique<SimSession>();
  SimRunResult result;
  ASSERT_TRUE(drive_off_on_the_empty_paper_map(*session, result));
  ASSERT_LT(pose_error_m(*session), 0.1);
  // The operator puts the robot where it is not: two metres off and turned half round.
  const hal::sim::RobotPose truth = session->world().robot().pose();
  char line[160];
  std::snprintf(line, sizeof line, R"({"cmd":"set_pose","x":%.3f,"y":%.3f,"yaw":%.3f})",
                truth.x_m + 2.0, truth.y_m, truth.yaw_rad + 3.0);
  hal::sim::MemoryCommandLink& link = session->command_link();
  hal::sim::MemoryCommandLink::Message reply;
  while (link.take_reply(reply)) {
  }
  ASSERT_TRUE(link.post(line));
  int stopped_after = -1;
  for (int c = 0; c < 20 && stopped_after < 0; ++c) {
    session->run_cycle(result);
    if (session->firmware().supervisor().active(StopReason::kLocalisationLost)) stopped_after = c;
  }
  ASSERT_GE(stopped_after, 0) << "the scan should have said the pose is wrong";
  EXPECT_LE(stopped_after, 3);
  EXPECT_FALSE(session->firmware().supervisor().motion_allowed());
  // A goal now is refused, and says why.
  ASSERT_TRUE(link.post(R"({"cmd":"goal","x":3.0,"y":3.0})"));
  session->run_cycle(result);
  std::string replies;
  while (link.take_reply(reply)) replies += std::string(reply.view()) + "\n";
  EXPECT_NE(replies.find("localisation lost"), std::string::npos) << replies;
  // The base stands while it is lost; standing, the localiser goes on looking.
  double moved_m = 0.0;
  hal::sim::RobotPose last = session->world().robot().pose();
  int found_after = -1;
  for (int c = 0; c < 600 && found_after < 0; ++c) {
    session->run_cycle(result);
    const hal::sim::RobotPose now = session->world().robot().pose();
    if (session->firmware().supervisor().active(StopReason::kLocalisationLost)) {
      moved_m += std::hypot(now.x_m - last.x_m, now.y_m - last.y_m);
    } else {
      found_after = c;
    }
    last = now;
  }
  EXPECT_LT(moved_m, 0.05);
  ASSERT_GE(found_after, 0) << "not found again in a minute";
  // Found, it goes on refining while it stands and is not yet localised (an update a second);
  // localised, it stands on an estimate within the spread that counts as localised.
  for (int c = 0; c < 100; ++c) session->run_cycle(result);
  EXPECT_LT(pose_error_m(*session), 0.20);
  EXPECT_EQ(session->firmware().localise_stage().status().health,
            planner::LocaliserHealth::kLocalised);
  RecordProperty("found_after_cycles", found_after);
}

// The operator's `localise`: the particles spread over the whole map, the base turns on the spot
// while the scan is matched against every place, and the robot is found where it stands once a
// full turn has confirmed the place.
TEST(LocalisationLoop, TheLocaliseCommandTurnsTheRobotOnTheSpotUntilItIsFound) {
  auto session = std::make_unique<SimSession>();
  SimRunResult result;
  ASSERT_TRUE(drive_off_on_the_empty_paper_map(*session, result));
  hal::sim::MemoryCommandLink& link = session->command_link();
  ASSERT_TRUE(link.post(R"({"cmd":"localise"})"));
  session->run_cycle(result);
  session->run_cycle(result);
  const LocaliseStage& stage = session->firmware().localise_stage();
  EXPECT_NE(stage.status().health, planner::LocaliserHealth::kLocalised);
  EXPECT_NE(stage.status().search, planner::GlobalSearch::kNone);
  const hal::sim::RobotPose start = session->world().robot().pose();
  double turned_rad = 0.0, last_yaw = start.yaw_rad, moved_m = 0.0;
  bool only_turned = true;
  int found_after = -1;
  for (int c = 0; c < 1200 && found_after < 0; ++c) {
    session->run_cycle(result);
    const hal::VelocityCommand& cmd = session->firmware().control_status().command;
    if (stage.status().search != planner::GlobalSearch::kNone) {
      only_turned = only_turned && cmd.vx_mps == 0.0f && cmd.vy_mps == 0.0f;
    }
    const hal::sim::RobotPose& truth = session->world().robot().pose();
    turned_rad += std::fabs(std::remainder(truth.yaw_rad - last_yaw, 2.0 * std::acos(-1.0)));
    last_yaw = truth.yaw_rad;
    moved_m = std::max(moved_m, std::hypot(truth.x_m - start.x_m, truth.y_m - start.y_m));
    if (stage.status().health == planner::LocaliserHealth::kLocalised &&
        session->firmware().supervisor().motion_allowed()) {
      found_after = c;
    }
  }
  ASSERT_GE(found_after, 0) << "not found in two minutes";
  EXPECT_EQ(stage.status().search, planner::GlobalSearch::kNone);
  EXPECT_EQ(stage.localiser().confirmed_searches(), 1u);
  EXPECT_TRUE(only_turned);
  EXPECT_LT(moved_m, 0.05);
  EXPECT_GT(turned_rad, 2.0 * std::acos(-1.0));  // at least the full turn that confirmed it
  EXPECT_LT(pose_error_m(*session), 0.15);
  RecordProperty("found_after_cycles", found_after);
}

}  // namespace
}  // namespace socnav::firmware
