#include "socnav/sim/sim_session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "../sim/shipped_scenario.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/sim/scenario.hpp"
#include "socnav/sim/navigation_summary.hpp"
#include "socnav/sim/scenario_file.hpp"
#include "socnav/sim/time_strip.hpp"

namespace socnav::firmware {
namespace {

// The social planner with a fixed number of trials: the same decisions on any machine, the
// emulated ones included (with the clock, a slow machine plans less).
Config repeatable_config() {
  Config config;
  config.planner.social_max_trials = 50;
  return config;
}

// The loop (sense, plan, control, report: the robot drives to the goal and stays there) on the
// simulated HAL touches no heap after the run's set-up: the firmware counts its own cycles, the
// session counts the world's steps, and the test counts both at once.
TEST(SimSession, TenThousandCyclesWithoutAHeapAllocation) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.render_camera = false;  // the people list is still made; keeps qemu runs short
  config.sim.lidar_link =
      SimLidarLinkKind::kDirect;  // the SCIP path has its own test below, shorter
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("paper", 7);
  ASSERT_TRUE(scenario);
  SimRunResult result;
  ASSERT_TRUE(session->begin_run(scenario.value(), 7));  // map, goal, first plan: may allocate
  const hal::alloc::Scope scope;
  session->run_cycles(10'000, result, /*stop_at_goal=*/false);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(result.cycles, 10'000u);
  const LoopStats& loop = session->firmware().executive().loop_stats();
  EXPECT_EQ(loop.cycles, 10'000u);
  EXPECT_EQ(loop.heap_allocations_after_init, 0u);
  EXPECT_EQ(session->world_heap_allocations(), 0u);
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kSense).count(), 10'000u);
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kSense).allocations(), 0u);
  // Through the CANopen base (the default link): its driver was timed in every cycle.
  EXPECT_EQ(session->firmware().base_io_report().reads.count, 10'000u);
  EXPECT_EQ(session->firmware().base_io_report().commands.count, 10'000u);
  // The sense stage saw the sensors' rates: one new scan per cycle, and the supervisor never
  // found a sensor stale (those checks run on the virtual clock; a deadline miss, which depends
  // on how loaded the host is, is not asserted on here).
  EXPECT_EQ(session->firmware().snapshot().scans_received, 10'000u);
  const Supervisor& supervisor = session->firmware().supervisor();
  EXPECT_EQ(supervisor.stop_count(StopReason::kLidarStale), 0u);
  EXPECT_EQ(supervisor.stop_count(StopReason::kOdometryStale), 0u);
  EXPECT_EQ(supervisor.stop_count(StopReason::kBaseFault), 0u);
}

// The same through the SCIP 2.0 emulator and the Hokuyo driver: every scan crosses loopback TCP.
TEST(SimSession, ScansThroughTheScipDriverWithoutAHeapAllocation) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  ASSERT_EQ(config.sim.lidar_link, SimLidarLinkKind::kScip);  // the default
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("paper", 7);
  ASSERT_TRUE(scenario);
  SimRunResult result;
  ASSERT_TRUE(session->begin_run(scenario.value(), 7));
  const hal::alloc::Scope scope;
  session->run_cycles(2'000, result, /*stop_at_goal=*/false);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(session->world_heap_allocations(), 0u);
  EXPECT_TRUE(result.metrics.reached_goal);
  // The first cycle runs before the sensor has finished its first scan; then one per cycle.
  EXPECT_EQ(session->firmware().snapshot().scans_received, 1'999u);
  const auto& driver = session->lidar_link().driver();
  // 40 Hz: four scans a cycle, all decoded, none missed; the last cycle's are still on their way
  // (in the emulator or the socket) when the run stops.
  EXPECT_GE(driver.counters().scans, 2'000u * 4 - 5);
  EXPECT_EQ(driver.counters().checksum_errors + driver.counters().malformed_frames, 0u);
  EXPECT_EQ(driver.counters().missed_scans, 0u);
  EXPECT_EQ(session->firmware().supervisor().stop_count(StopReason::kLidarStale), 0u);
}

TEST(SimSession, FollowsTheFourteenMovePathToTheGoal) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(repeatable_config()));
  auto scenario = test::shipped_scenario("empty", 3);
  SimRunResult result;
  ASSERT_TRUE(session->run(scenario.value(), 3, 0, result));
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(result.metrics.wall_contacts, 0u);
  const planner::Navigation& nav = session->firmware().navigation();
  EXPECT_EQ(nav.grid_path().size(), 15u);  // 14 moves
  EXPECT_NE(nav.path().smoothing, planner::Smoothing::kPolyline);
  // 14 moves of 0.75 to 1.06 m at 0.22 m/s, with turns and the approach: 14 to 20 steps.
  EXPECT_GT(result.metrics.steps_to_goal, 13.0);
  EXPECT_LT(result.metrics.steps_to_goal, 20.0);
}

TEST(SimSession, AnUnreachableGoalIsReportedBeforeTheRobotMoves) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(repeatable_config()));
  auto scenario = test::shipped_scenario("empty", 1);
  scenario.value().goal = hal::sim::cell_centre(scenario.value(), 6, 5);  // inside the wall
  SimRunResult result;
  const hal::Status status = session->run(scenario.value(), 1, 0, result);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.view().find("obstacle"), std::string_view::npos);
}

// The operator's commands in the middle of a run, through the same channel as on the robot: a
// goal in a wall is refused and the run goes on as before; stop holds the base until resume;
// none of it touches the heap.
TEST(SimSession, CommandsDuringARunActAndNeverTouchTheHeap) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("empty", 1);
  ASSERT_TRUE(session->begin_run(scenario.value(), 1));
  hal::sim::MemoryCommandLink& link = session->command_link();
  hal::sim::MemoryCommandLink::Message reply;
  SimRunResult result;
  const hal::alloc::Scope scope;
  session->run_cycles(20, result, false);
  ASSERT_TRUE(link.take_reply(reply));  // the scenario's goal, posted at the start
  EXPECT_EQ(reply.view().rfind("{\"ok\":true,\"cmd\":\"goal\",\"goal_state\":\"active\"", 0), 0u)
      << reply.c_str();
  const double goal_x = session->firmware().navigation().goal_x_m();

  ASSERT_TRUE(link.post(R"({"cmd":"goal","x":4.875,"y":3.375,"id":1})"));  // cell (6, 4): the wall
  session->run_cycles(1, result, false);
  ASSERT_TRUE(link.take_reply(reply));
  EXPECT_NE(reply.view().find("\"id\":1,\"error\":\"refused\""), std::string_view::npos)
      << reply.c_str();
  EXPECT_EQ(session->firmware().navigation().state(), planner::NavigationState::kFollowing);
  EXPECT_EQ(session->firmware().navigation().goal_x_m(), goal_x);

  ASSERT_TRUE(link.post(R"({"cmd":"stop"})"));
  session->run_cycles(1, result, false);
  const double held_at_m = session->world().robot().distance_travelled_m();
  session->run_cycles(30, result, false);
  EXPECT_TRUE(session->firmware().supervisor().active(StopReason::kOperatorStop));
  EXPECT_NEAR(session->world().robot().distance_travelled_m(), held_at_m, 0.02);  // braking only
  ASSERT_TRUE(link.post(R"({"cmd":"resume"})"));
  session->run_cycles(0, result);
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(session->firmware().command_channel().counters().refused, 1u);
  EXPECT_EQ(session->firmware().command_channel().counters().executed, 3u);
}

TEST(SimSession, AStalledLidarMakesTheSupervisorHoldTheRobot) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(repeatable_config()));
  auto scenario = test::shipped_scenario("empty", 1);
  SimRunResult result;
  ASSERT_TRUE(session->run(scenario.value(), 1, 5, result));
  EXPECT_EQ(session->firmware().supervisor().stop_count(StopReason::kLidarStale), 0u);
  // Same world, sensor stalls from the start: after the 200 ms timeout the robot is held.
  hal::sim::SimWorld& world = session->world();
  ASSERT_TRUE(world.load(scenario.value(), world_settings(Config{}), 1));
  world.lidar().set_fault(hal::sim::SensorFault::kStall);
  Firmware& firmware = session->firmware();
  firmware.begin_run();
  for (int c = 0; c < 10; ++c) {
    firmware.run_cycle();
    world.step(100 * hal::kNsPerMs);
  }
  EXPECT_TRUE(firmware.supervisor().active(StopReason::kLidarStale));
  EXPECT_GE(firmware.supervisor().stopped_cycles(), 7u);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// The laser path in the loop: scans through the SCIP driver, legs fused with the camera's people,
// tracks in the odometry frame.
// People the lidar can see (near, and no wall between) are tracked where they are.
TEST(SimSession, TracksThePeopleTheLidarSees) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(repeatable_config()));
  auto scenario = test::shipped_scenario("paper", 3);
  ASSERT_TRUE(scenario);
  SimRunResult result;
  ASSERT_TRUE(session->begin_run(scenario.value(), 3));
  int seen = 0, tracked = 0;
  std::uint32_t confirmed_by_camera = 0;
  for (int block = 0; block < 80; ++block) {
    session->run_cycles(5, result, /*stop_at_goal=*/false);
    confirmed_by_camera += session->firmware().track_stage().fused().matched;
    const auto& tracks = session->firmware().people().tracker().tracks();
    const hal::sim::RobotPose& robot = session->world().robot().pose();
    for (const hal::sim::SimPerson& person : session->world().people()) {
      const hal::sim::Point2 p = person.position();
      const double d = std::hypot(p.x_m - robot.x_m, p.y_m - robot.y_m);
      const double bearing = std::atan2(p.y_m - robot.y_m, p.x_m - robot.x_m);
      const double wall = session->world().map().cast_ray(robot.x_m, robot.y_m, bearing, d);
      if (d > 5.0 || wall >= 0.0) continue;  // too far, or a wall before the person
      ++seen;
      for (const perception::Track& t : tracks) {
        if (t.confirmed && std::hypot(t.state(0) - p.x_m, t.state(1) - p.y_m) < 0.5) {
          ++tracked;
          break;
        }
      }
    }
  }
  ASSERT_GT(seen, 10);
  EXPECT_GT(tracked, seen * 6 / 10) << tracked << " of " << seen;
  EXPECT_GT(confirmed_by_camera, 0u);  // the camera's people reached the fusion
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kLegs).allocations(), 0u);
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kTrack).allocations(), 0u);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// Eye contact in the loop: the simulated camera's p_gaze reaches each track through the fusion;
// people who look at the robot become aware (G = +1) once in view for epsilon, the others never.
TEST(SimSession, PeopleWhoLookAtTheRobotBecomeAware) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(repeatable_config()));
  int lookers_aware = 0, others_aware = 0, lookers = 0, others = 0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    auto scenario = test::shipped_scenario("paper", seed);
    ASSERT_TRUE(scenario);
    SimRunResult result;
    ASSERT_TRUE(session->begin_run(scenario.value(), seed));
    const auto people = session->world().people();
    std::vector<bool> became_aware(people.size(), false);
    for (int cycle = 0; cycle < 500; ++cycle) {
      session->run_cycles(1, result, /*stop_at_goal=*/false);
      const auto& tracks = session->firmware().people().tracker().tracks();
      for (std::size_t k = 0; k < people.size(); ++k) {
        const hal::sim::Point2 p = session->world().people()[k].position();
        for (const perception::Track& t : tracks) {
          if (std::hypot(t.state(0) - p.x_m, t.state(1) - p.y_m) < 0.4 &&
              session->firmware().awareness().awareness(t.id) == 1) {
            became_aware[k] = true;
          }
        }
      }
    }
    for (std::size_t k = 0; k < people.size(); ++k) {
      const bool looks = session->world().people()[k].looks_at_robot();
      (looks ? lookers : others) += 1;
      (looks ? lookers_aware : others_aware) += became_aware[k] ? 1 : 0;
    }
  }
  ASSERT_GT(lookers, 0);
  ASSERT_GT(others, 0);
  EXPECT_GT(lookers_aware, 0) << "of " << lookers << " who look";
  EXPECT_EQ(others_aware, 0) << "of " << others << " who do not";
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// The social planner in the loop: someone who stands on the path and does not look at the robot
// makes it wait at a distance; after the block time it replans round them (Avoid), keeping
// R_non_aware from them, and reaches the goal without touching them. An open hall, so that
// there is a polite way round.
// Confirmed tracks after a few seconds parked among the depot map's posts (nobody about).
std::size_t tracks_among_posts(double static_map_tolerance_m, std::uint64_t& explained) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.perception.static_map_tolerance_m = static_map_tolerance_m;
  EXPECT_TRUE(session->init(config));
  static hal::sim::ScenarioTemplate parked;
  (void)parked.map_file.assign(SOCNAV_SOURCE_DIR "/tests/data/maps/depot.yaml");
  parked.robot_start = {19.0, 7.7, 0.0};
  parked.goal = {19.3, 7.7};
  parked.time_limit_ns = 0;
  EXPECT_TRUE(session->load_map_file(parked.map_file.c_str()));
  auto scenario = session->scenario(parked, 1);
  EXPECT_TRUE(scenario);
  EXPECT_TRUE(session->begin_run(scenario.value(), 1));
  SimRunResult result;
  session->run_cycles(50, result, /*stop_at_goal=*/false);
  std::size_t confirmed = 0;
  for (const perception::Track& t : session->firmware().people().tracker().tracks())
    confirmed += t.confirmed ? 1 : 0;
  explained = session->firmware().track_stage().map_explained();
  return confirmed;
}

TEST(SimSession, LegsTheStaticMapExplainsAreNotTracked) {
  std::uint64_t explained = 0;
  // Without the map's check the depot's posts, either side of the robot, are leg-like enough to
  // be tracked as people standing still (who would hold the robot in the aisle for good).
  EXPECT_GE(tracks_among_posts(0.0, explained), 1u);
  EXPECT_EQ(explained, 0u);
  EXPECT_EQ(tracks_among_posts(0.15, explained), 0u);
  EXPECT_GT(explained, 0u);
}

// A 14 x 6-cell hall with no one in it; the robot starts at its west end, in the middle row, and
// its goal is the east end.
hal::sim::Scenario empty_hall() {
  static constexpr std::string_view kHall[] = {
      "################", "#..............#", "#..............#", "#..............#",
      "#..............#", "#..............#", "#..............#", "################"};
  hal::sim::Scenario hall = test::shipped_scenario("empty", 1).value();
  hall.map_rows.clear();
  for (std::string_view row : kHall) (void)hall.map_rows.try_push_back(row);
  hall.robot_start = {1.5 * 0.75, 4.5 * 0.75, 0.0};  // row 3 from the bottom, the hall's middle
  hall.goal = {13.5 * 0.75, 4.5 * 0.75};
  return hall;
}

// The continuous variant on the paper's scenario (seed 3), begun: a light search and belief keep
// emulated runs (aarch64 and armhf under qemu) inside the cycle, where the supervisor would
// otherwise stop the robot for missed deadlines (its rollouts cost more than the grid model's).
::testing::AssertionResult begin_continuous_paper_run(SimSession& session) {
  Config config = repeatable_config();
  config.planner.social_model = SocialModelKind::kContinuous;
  config.planner.social_scenarios = 20;
  config.planner.social_max_trials = 5;
  config.planner.belief_particles = 1000;
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  if (!session.init(config)) return ::testing::AssertionFailure() << "init";
  auto scenario = test::shipped_scenario("paper", 3);
  if (!scenario || !session.begin_run(scenario.value(), 3))
    return ::testing::AssertionFailure() << "begin_run";
  return ::testing::AssertionSuccess();
}

TEST(SimSession, APersonStandingOnThePathLeadsToWaitThenAvoid) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.social_max_trials = 100;  // repeatable, and quick under qemu
  // The base in memory. Through the CANopen link the odometry differs by millimetres, and on
  // these seeds each Avoid then takes the other side of the person from the last, so that the
  // robot goes to and fro past them: a limit of the replanning (no memory of the side taken),
  // which this test of Wait and Avoid does not judge.
  config.sim.base_link = SimBaseLinkKind::kDirect;
  ASSERT_TRUE(session->init(config));
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec standing;
  standing.start = {7.5 * 0.75, 4.5 * 0.75};  // on the straight path, halfway
  standing.mode = hal::sim::WalkMode::kStand;
  standing.looks_at_robot = false;
  ASSERT_TRUE(hall.people.try_push_back(standing));
  const hal::Status begun = session->begin_run(hall, 1);
  ASSERT_TRUE(begun) << begun.error().message.c_str();
  const std::uint32_t paths_before = session->firmware().navigation().path_version();
  SimRunResult result;
  session->run_cycles(3000, result);
  const PlanStage& plan = session->firmware().plan_stage();
  EXPECT_GT(plan.decisions(planner::SocialAction::kWait), 10u);
  EXPECT_GE(plan.decisions(planner::SocialAction::kAvoid), 1u);
  EXPECT_GT(session->firmware().navigation().path_version(),
            paths_before);  // a new path round them
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ((result.metrics.collisions_robot + result.metrics.collisions_walker), 0u);
  EXPECT_GT(result.metrics.min_person_distance_m, 0.5);
}

// The wait-distance figures split by awareness as the paper defines it: a person who looks at the
// robot is aware once the eye contact has lasted epsilon, not from the start. The same person
// standing on the path, looking at the robot: with epsilon longer than the run they never become
// aware, and every wait counts as near a non-aware person who looks; with a short one they are
// aware within a second of coming into view, and the waits near them count as aware.
SimRunResult wait_near_a_standing_looker(double epsilon_s) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.social_max_trials = 100;
  config.perception.awareness_epsilon_s = epsilon_s;
  EXPECT_TRUE(session->init(config));
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec standing;
  standing.start = {7.5 * 0.75, 4.5 * 0.75};
  standing.mode = hal::sim::WalkMode::kStand;
  standing.looks_at_robot = true;
  EXPECT_TRUE(hall.people.try_push_back(standing));
  EXPECT_TRUE(session->begin_run(hall, 1));
  SimRunResult result;
  session->run_cycles(300, result);  // 30 s: the robot reaches them and waits
  return result;
}

TEST(SimSession, WaitsCountNearAnAwarePersonOnlyOnceTheEyeContactHasLastedEpsilon) {
  const SimRunResult never = wait_near_a_standing_looker(60.0);
  EXPECT_GT(never.metrics.wait_non_aware.cycles, 0u);
  EXPECT_EQ(never.metrics.wait_aware.cycles, 0u);
  const SimRunResult soon = wait_near_a_standing_looker(0.5);
  EXPECT_GT(soon.metrics.wait_aware.cycles, 0u);
  EXPECT_EQ(soon.metrics.wait_non_aware.cycles, 0u);
  EXPECT_LE(soon.metrics.wait_aware_known.cycles, soon.metrics.wait_aware.cycles);
}

// An unaware walker coming down a hall on a slant meets the robot's way just where the robot would
// be: to the grid model they stay a cell aside until the last moment. The walker guard holds the
// robot while they cross, and it goes on after them.
SimRunResult slanting_walker_run(bool guard, std::uint64_t& holds) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.walker_guard = guard;
  config.planner.give_way = false;  // the guard alone: the give-way step has its own test
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  SimRunResult result;
  if (!session->init(config)) return result;
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec walker;
  walker.start = {7.0, 5.1};
  walker.mode = hal::sim::WalkMode::kWaypoints;
  walker.speed_mps = 0.5;
  walker.looks_at_robot = false;
  (void)walker.waypoints.try_push_back({2.0, 3.0});
  (void)walker.waypoints.try_push_back({1.2, 1.2});  // and on, out of the way
  (void)hall.people.try_push_back(walker);
  if (!session->begin_run(hall, 1)) return result;
  session->run_cycles(1500, result);
  holds = session->firmware().plan_stage().walker_guard_holds();
  return result;
}

TEST(SimSession, TheWalkerGuardHoldsTheRobotOutOfASlantingWalkersWay) {
  std::uint64_t holds = 0;
  const SimRunResult guarded = slanting_walker_run(true, holds);
  EXPECT_GT(holds, 0u);
  EXPECT_EQ((guarded.metrics.collisions_robot + guarded.metrics.collisions_walker), 0u);
  EXPECT_GT(guarded.metrics.min_person_distance_m, 0.45);  // touching is 0.435
  EXPECT_TRUE(guarded.metrics.reached_goal);
  const SimRunResult unguarded = slanting_walker_run(false, holds);
  EXPECT_EQ(holds, 0u);
  EXPECT_LT(unguarded.metrics.min_person_distance_m, guarded.metrics.min_person_distance_m);
}

// An unaware walker coming head-on down the robot's own line: the robot waits for them (they
// have not seen it), and a robot that only waits is walked into. Giving way, it steps off their
// line and lets them by.
SimRunResult head_on_walker_run(bool give_way, std::uint64_t& steps) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.give_way = give_way;
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  // The step on the true pose (the odometry here is exact): the localiser's few centimetres and
  // its share of a slow emulated cycle are the LocalisationLoop tests' subject, not this one's.
  config.localisation.enabled = false;
  SimRunResult result;
  if (!session->init(config)) return result;
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec walker;
  walker.start = {8.5, hall.robot_start.y_m};
  walker.mode = hal::sim::WalkMode::kWaypoints;
  walker.speed_mps = 0.7;
  walker.looks_at_robot = false;
  (void)walker.waypoints.try_push_back({0.6, hall.robot_start.y_m});
  (void)hall.people.try_push_back(walker);
  if (!session->begin_run(hall, 1)) return result;
  session->run_cycles(1500, result);
  steps = session->firmware().plan_stage().decisions(planner::SocialAction::kGiveWay);
  return result;
}

TEST(SimSession, GivingWayKeepsAHeadOnUnawareWalkerOff) {
  std::uint64_t steps = 0;
  const SimRunResult giving = head_on_walker_run(true, steps);
  EXPECT_GT(steps, 0u);
  EXPECT_EQ(giving.metrics.collisions_robot + giving.metrics.collisions_walker, 0u);
  EXPECT_GT(giving.metrics.min_person_distance_m, 0.45);  // touching is 0.435
  EXPECT_TRUE(giving.metrics.reached_goal);
  EXPECT_EQ(giving.metrics.wall_contacts, 0u);
  const SimRunResult waiting = head_on_walker_run(false, steps);
  EXPECT_EQ(steps, 0u);
  EXPECT_GT(waiting.metrics.collisions_walker, 0u);
}

// A base that stops in a doorway is in the way of everyone who comes through it. The hall is cut
// by a wall with a door 1.5 m wide, and someone who has not seen the robot stands 2 m past it,
// 0.75 m beside its way: the model has the robot wait for them. With passages left alone it
// waits in the door; with the rule it goes on through and out of it, and waits there.
struct DoorwayRun {
  SimRunResult result;
  std::uint64_t standing_at_the_door = 0;  // cycles standing within half a metre of the door
  std::uint64_t passage_goes = 0;
};
DoorwayRun doorway_run(double passage_width_m) {
  struct AtTheDoor final : TraceSink {
    std::uint64_t standing = 0;
    void write(const TraceCycle& c) override {
      if (std::abs(c.robot_speed_mps) < 0.02 && c.robot_x_m > 5.5 && c.robot_x_m < 7.25) ++standing;
    }
  } door;
  DoorwayRun run;
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.social_max_trials = 30;
  config.planner.passage_width_m = passage_width_m;
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  config.sim.render_camera = false;  // keeps qemu runs short
  if (!session->init(config)) return run;
  session->set_trace_sink(&door, 0);
  static constexpr std::string_view kDoorway[] = {"####################", "#.......#..........#",
                                                  "#..................#", "#..................#",
                                                  "#.......#..........#", "#.......#..........#",
                                                  "#.......#..........#", "####################"};
  hal::sim::Scenario hall = empty_hall();
  hall.map_rows.clear();
  for (std::string_view row : kDoorway) (void)hall.map_rows.try_push_back(row);
  hall.goal = {17.5 * 0.75, hall.robot_start.y_m};
  hal::sim::PersonSpec standing;
  standing.start = {11.5 * 0.75, 5.5 * 0.75};  // the door is x 6 to 6.75, y 3 to 4.5
  standing.mode = hal::sim::WalkMode::kStand;
  standing.looks_at_robot = false;
  (void)hall.people.try_push_back(standing);
  if (!session->begin_run(hall, 1)) return run;
  session->run_cycles(1500, run.result);
  run.standing_at_the_door = door.standing;
  run.passage_goes = session->firmware().plan_stage().passage_goes();
  return run;
}

TEST(SimSession, ADoorwayIsNoPlaceToWait) {
  const DoorwayRun through = doorway_run(1.8);
  const DoorwayRun waiting = doorway_run(0.0);
  EXPECT_GT(waiting.standing_at_the_door, 100u);
  EXPECT_EQ(waiting.passage_goes, 0u);
  EXPECT_GT(through.passage_goes, 0u);
  EXPECT_LT(through.standing_at_the_door, waiting.standing_at_the_door / 4);
  for (const DoorwayRun* r : {&through, &waiting})
    EXPECT_EQ(r->result.metrics.collisions_robot + r->result.metrics.collisions_walker, 0u);
}

// The run's Fig. 7: a panel at the start of each planning step, every cycle passed on to the
// trace sink behind, and one drawn window per panel.
TEST(SimSession, TheTimeStripHasAPanelForEachStep) {
  struct Counting final : TraceSink {
    std::uint64_t cycles = 0;
    void write(const TraceCycle&) override { ++cycles; }
  } behind;
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  ASSERT_TRUE(session->init(config));
  auto strip = std::make_unique<TimeStrip>();
  strip->begin(*session, 3.0, &behind);
  session->set_trace_sink(strip.get(), 0);
  auto scenario = test::shipped_scenario("paper", 1);
  ASSERT_TRUE(scenario);
  ASSERT_TRUE(session->begin_run(scenario.value(), 1));
  SimRunResult result;
  session->run_cycles(200, result, false);  // 20 s: steps from 0, 3, ... 18 s
  EXPECT_EQ(behind.cycles, 200u);
  EXPECT_EQ(strip->panels(), 7u);
  EXPECT_EQ(strip->steps_left_out(), 0u);
  const std::string path = ::testing::TempDir() + "strip.svg";
  ASSERT_TRUE(strip->write_svg(path.c_str(), result));
  std::ifstream in(path);
  const std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::size_t panels = 0;
  for (std::size_t at = svg.find("<g>"); at != std::string::npos; at = svg.find("<g>", at + 1))
    ++panels;
  EXPECT_EQ(panels, 7u);
  EXPECT_NE(svg.find("7: t 18."), std::string::npos);
  std::remove(path.c_str());
  // A run with no cycle yet has nothing to draw, and says so.
  strip->begin(*session, 3.0, nullptr);
  EXPECT_FALSE(strip->write_svg(path.c_str(), result));
}

// The continuous variant samples each new path (with the room beside it, a cost that grows with
// the path's length) in the plan stage, not in the belief stage's small budget: on the first
// cycle of a path the belief finds no samples yet and the decision is Wait; from the next, it
// plans.
TEST(SimSession, TheContinuousVariantPreparesEachNewPathInThePlanStage) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(begin_continuous_paper_run(*session));
  const Firmware& fw = session->firmware();
  EXPECT_NE(fw.social_planner().prepared_path_version(), fw.navigation().path_version());
  SimRunResult result;
  session->run_cycles(1, result, false);
  EXPECT_TRUE(fw.plan_stage().last_decision().no_path);
  EXPECT_EQ(fw.social_planner().prepared_path_version(), fw.navigation().path_version());
  session->run_cycles(1, result, false);
  EXPECT_FALSE(fw.plan_stage().last_decision().no_path);
}

// The continuous variant in the loop: the paper's scenario to the goal, clear of the walls while
// it slows and steps aside, with no heap after the run's set-up.
TEST(SimSession, TheContinuousVariantGoesOnWithoutTheHeapOrAWall) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(begin_continuous_paper_run(*session));
  const hal::alloc::Scope scope;
  SimRunResult result;
  // About 600 cycles to the goal on the host. Under emulation cycles overrun the real-time period
  // and the supervisor rightly holds the robot for them, so only most of the way is asked there.
  session->run_cycles(1200, result);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(result.metrics.path_length_m, 6.0);
  EXPECT_EQ(result.metrics.wall_contacts, 0u);
  EXPECT_EQ(result.metrics.collisions_robot, 0u);
  const PlanStage& plan = session->firmware().plan_stage();
  EXPECT_GT(plan.decisions(planner::SocialAction::kGo), 0u);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// The camera path on the simulated camera's frames: the persons and gaze stages confirm the
// laser's people in depth and judge their eye contact from the rendered eyes, with no truth of
// anyone's gaze in the loop (the camera model's people list is not read). Someone who looks at
// the robot becomes aware after epsilon; someone facing it whose eyes are elsewhere never does.
TEST(SimSession, WithTheVisionStagesALookerBecomesAwareFromPixelsAndTheOtherNever) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.perception.camera_people = CameraPeopleSource::kVision;
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  ASSERT_TRUE(session->init(config));
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec looker;
  looker.start = {4.0, 3.0};  // 2.9 m ahead, a little to the right
  looker.looks_at_robot = true;
  ASSERT_TRUE(hall.people.try_push_back(looker));
  hal::sim::PersonSpec other;  // steps towards the robot, then stands facing it
  other.start = {4.6, 3.9};
  other.mode = hal::sim::WalkMode::kWaypoints;
  other.speed_mps = 0.2;
  ASSERT_TRUE(other.waypoints.try_push_back({4.1, 3.9}));
  ASSERT_TRUE(hall.people.try_push_back(other));
  ASSERT_TRUE(session->begin_run(hall, 1));
  ASSERT_TRUE(session->command_link().post(R"({"cmd":"cancel"})"));  // the robot stays put
  SimRunResult result;
  session->run_cycles(10, result, false);  // tracks confirmed, the goal cancelled
  const hal::alloc::Scope scope;
  session->run_cycles(110, result, false);
  EXPECT_EQ(scope.allocations(), 0u);

  const Firmware& fw = session->firmware();
  EXPECT_FALSE(fw.snapshot().camera_people.valid);  // no detector's list in the loop
  // Two heads in view: more than one judged a run. The stage runs every cycle on x86-64, every
  // second or third on the Jetsons' tables; under emulation it may also give way to the planner.
  const StageStats& persons = fw.executive().stage_stats(StageId::kPersons);
  const std::uint32_t every = fw.config().stages[index_of(StageId::kPersons)].rate_divisor;
  EXPECT_EQ(persons.count() + persons.skips(), (120u + every - 1) / every);
  EXPECT_GT(persons.count(), 10u);
  EXPECT_GT(fw.gaze_stage().heads_judged(), persons.count());
  const auto awareness_near = [&](hal::sim::Point2 p) {
    for (const perception::Track& t : fw.people().tracker().tracks()) {
      if (t.confirmed && std::hypot(t.state(0) - p.x_m, t.state(1) - p.y_m) < 0.5) {
        return fw.awareness().awareness(t.id);
      }
    }
    return 0;  // not tracked
  };
  EXPECT_EQ(awareness_near(session->world().people()[0].position()), 1);
  EXPECT_EQ(awareness_near(session->world().people()[1].position()), -1);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// A scripted scene where the robot's knowledge of awareness is what decides: someone stands a
// cell beside the straight path, looking at the robot from the start. Once their eye contact has
// lasted epsilon the robot knows they are aware, and R_aware (0.75 m) lets it pass a cell away;
// a planner that ignores awareness keeps R_non_aware (1.5 m) from them, waits, and after the
// block time goes round: later to the goal, and with more time standing.
SimRunResult pass_a_looker_beside_the_path(PlannedAwareness planned) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.social_max_trials = 100;
  config.planner.awareness = planned;
  EXPECT_TRUE(session->init(config));
  hal::sim::Scenario hall = empty_hall();
  hal::sim::PersonSpec looker;
  looker.start = {7.5 * 0.75, 5.5 * 0.75};  // the cell beside the path's, halfway
  looker.mode = hal::sim::WalkMode::kStand;
  looker.looks_at_robot = true;
  EXPECT_TRUE(hall.people.try_push_back(looker));
  EXPECT_TRUE(session->begin_run(hall, 1));
  SimRunResult result;
  session->run_cycles(900, result);
  return result;
}

TEST(SimSession, IgnoringAwarenessMakesTheRobotWaitForSomeoneWhoHasSeenIt) {
  const SimRunResult observed = pass_a_looker_beside_the_path(PlannedAwareness::kObserved);
  const SimRunResult ignored = pass_a_looker_beside_the_path(PlannedAwareness::kIgnored);
  ASSERT_TRUE(observed.metrics.reached_goal);
  ASSERT_TRUE(ignored.metrics.reached_goal);
  EXPECT_EQ(observed.metrics.people_aware, 1u);
  EXPECT_EQ(observed.metrics.people_aware_learnt, 1u);
  EXPECT_EQ(observed.metrics.collisions_robot + observed.metrics.collisions_walker, 0u);
  EXPECT_EQ(ignored.metrics.collisions_robot + ignored.metrics.collisions_walker, 0u);
  EXPECT_GT(ignored.metrics.wait_non_aware.cycles + ignored.metrics.wait_aware.cycles, 0u);
  EXPECT_GT(ignored.metrics.steps_to_goal, observed.metrics.steps_to_goal + 1.0);
  EXPECT_GT(ignored.metrics.wait_time_s, observed.metrics.wait_time_s + 2.0);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// A short batch with the search capped by trials repeats exactly: these figures, to the last bit
// (the paper scenario, seeds 1 to 3, 30 trials a decision), computed from the runs' traces.
TEST(SimSession, ACappedBatchHasExactFigures) {
#if !defined(__x86_64__) && !defined(__aarch64__)
  // x86-64 and aarch64 compute alike (no fused multiply-adds, Eigen's scalar code: see
  // toolchain/cmake/warnings.cmake), and their flight recordings replay on each other. 32-bit
  // ARM's maths library may round differently: it repeats its own figures exactly.
  GTEST_SKIP() << "the exact figures are x86-64's and aarch64's";
#endif
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.planner.social_max_trials = 30;
  config.sim.render_camera = false;
  // In memory: over SCIP the scans cross a loopback socket, and on a busy machine a scan's last
  // bytes may reach the driver a cycle later.
  config.sim.lidar_link = SimLidarLinkKind::kDirect;
  ASSERT_TRUE(session->init(config));
  std::vector<SimRunResult> runs(3);
  std::uint64_t cuts = 0;
  for (std::uint64_t k = 0; k < runs.size(); ++k) {
    auto scenario = test::shipped_scenario("paper", 1 + k);
    ASSERT_TRUE(scenario);
    ASSERT_TRUE(session->run(scenario.value(), 1 + k, 0, runs[k]));
    cuts += session->firmware().plan_stage().deadline_cuts();  // the stage's count is per run
  }
  // A run depends on its seed alone, not on the runs before it: the last seed, run first in a
  // session of its own, goes the same way (nothing of a run, the base's ramp included, is left
  // to the next).
  auto alone = std::make_unique<SimSession>();
  ASSERT_TRUE(alone->init(config));
  SimRunResult alone_run;
  auto last = test::shipped_scenario("paper", runs.size());
  ASSERT_TRUE(last);
  ASSERT_TRUE(alone->run(last.value(), runs.size(), 0, alone_run));
  cuts += alone->firmware().plan_stage().deadline_cuts();
  // The figures repeat only where no decision followed the clock: a cycle late past its
  // deadline, a stage skipped for want of time, or a search cut by the deadline before its 30
  // trials (a sanitizer's build, or a loaded machine, runs slower).
  const Executive& executive = session->firmware().executive();
  std::uint64_t skips = 0;
  for (std::size_t k = 0; k < kStageCount; ++k)
    skips += executive.stage_stats(static_cast<StageId>(k)).skips();
  const std::uint64_t misses = executive.loop_stats().deadline_misses;
  if (misses + skips + cuts > 0) {
    GTEST_SKIP() << "the clock decided here: " << misses << " deadline misses, " << skips
                 << " stage skips, " << cuts << " searches cut short";
  }
  const NavigationSummary s = summarise(runs);
  EXPECT_EQ(s.reached_goal, 3u);
  EXPECT_EQ(s.collisions, 0u);
  // Through the CANopen base (the default link): the loop's pose is the master's odometry, kept
  // on the map by the localiser.
  EXPECT_DOUBLE_EQ(s.steps_mean, 19.330666666666669);
  EXPECT_DOUBLE_EQ(s.steps_std, 1.6830279590996207);
  EXPECT_DOUBLE_EQ(s.wait_distance_aware_mean_m, 1.8741265049563278);
  EXPECT_DOUBLE_EQ(s.wait_distance_non_aware_mean_m, 2.7122897118335336);
  EXPECT_DOUBLE_EQ(s.closest_unaware_approach_mean_m, 4.1554044169521003);
  EXPECT_DOUBLE_EQ(s.min_person_distance_m, 0.46700744195973115);
  EXPECT_EQ(alone_run.cycles, runs.back().cycles);
  EXPECT_EQ(alone_run.metrics.steps_to_goal, runs.back().metrics.steps_to_goal);
  EXPECT_EQ(alone_run.metrics.min_person_distance_m, runs.back().metrics.min_person_distance_m);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// A crossing of zara01's first 30 s among its recorded people (the excerpt in tests/data): they
// are replayed, not simulated, so they walk where they walked whatever the robot does; the robot
// still reaches the other side, and any contact is theirs, not the robot's.
TEST(SimSession, TheRobotCrossesARecordedCrowd) {
  const std::string text = std::string(R"(map:
  resolution_m: 0.75
  origin: [-1.5, -1.5]
  rows: ["##########################", "#........................#", "#........................#",
         "#........................#", "#........................#", "#........................#",
         "#........................#", "#........................#", "#........................#",
         "#........................#", "#........................#", "#........................#",
         "#........................#", "#........................#", "#........................#",
         "#........................#", "#........................#", "#........................#",
         "#........................#", "##########################"]
start: [8.6, 0.0]
start_yaw_deg: 90
goal: [8.6, 11.6]
time_limit_s: 120
crowd: {file: annotation.vsp, format: ucy_vsp, start_s: 0}
)");
  auto t = load_scenario_text(text.c_str(), "crossing.yaml",
                              SOCNAV_SOURCE_DIR "/tests/data/trajectories/zara01_splines");
  ASSERT_TRUE(t) << t.error().message.c_str();
  static hal::sim::ScenarioTemplate crossing;
  crossing = t.value();
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.render_camera = false;
  ASSERT_TRUE(session->init(config));
  ASSERT_TRUE(session->load_crowd(crossing.crowd));
  auto scenario = session->scenario(crossing, 1);
  ASSERT_TRUE(scenario);
  EXPECT_EQ(session->crowd_left_out(), 0u);
  ASSERT_GT(scenario.value().people.size(), 5u);
  ASSERT_TRUE(session->begin_run(scenario.value(), 1));
  SimRunResult result;
  std::size_t most_present = 0;
  bool recorded_ids = true;
  const hal::alloc::Scope scope;
  session->start_result(result);
  for (int c = 0; c < 1200 && !session->world().stats().reached_goal; ++c) {
    session->run_cycle(result);
    most_present = std::max(most_present, session->last_trace().people.size());
    for (const TracePerson& p : session->last_trace().people)
      recorded_ids = recorded_ids && p.id > TracePerson::kRecordedIdBase;
  }
  session->finish_result(result);
  EXPECT_EQ(scope.allocations(), 0u);  // the replay reads memory only
  EXPECT_TRUE(session->world().stats().reached_goal);
  EXPECT_GE(most_present, 5u);
  EXPECT_TRUE(recorded_ids);
  EXPECT_EQ(result.metrics.collisions_robot, 0u);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

// The shipped fault scenario: a silent lidar (10-12 s) and a CPU hog that makes the stages
// overrun (40-41 s) each stop the robot within the sensor's timeout and the cycle after, with
// no contact; the robot goes on once they clear and reaches the goal. A frozen camera (25-28 s)
// is no stop: without camera.required the laser alone tracks people.
TEST(SimSession, InjectedFaultsEndInAStopNotAContact) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.render_camera = false;
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("paper_faults", 1);
  ASSERT_TRUE(scenario);
  ASSERT_EQ(scenario.value().faults.size(), 3u);
  ASSERT_TRUE(session->begin_run(scenario.value(), 1));
  SimRunResult result;
  double lidar_stop_s = -1.0, hog_stop_s = -1.0;
  bool held_through_lidar = true, held_through_hog = true;
  session->start_result(result);
  for (int c = 0; c < 1200 && !session->world().stats().reached_goal; ++c) {
    session->run_cycle(result);
    const TraceCycle& t = session->last_trace();
    const Supervisor& s = session->firmware().supervisor();
    // (Under emulation cycles may miss their deadline anywhere: the hog's stop is the first
    // from its start.)
    if (lidar_stop_s < 0 && s.active(StopReason::kLidarStale)) lidar_stop_s = t.t_s;
    if (hog_stop_s < 0 && t.t_s > 40.0 && s.active(StopReason::kDeadlineMiss)) hog_stop_s = t.t_s;
    // From a cycle after the stop was raised until the fault clears, no motion is allowed.
    if (t.t_s > 10.5 && t.t_s < 12.0) held_through_lidar = held_through_lidar && !t.motion_allowed;
    if (t.t_s > 40.2 && t.t_s < 41.0) held_through_hog = held_through_hog && !t.motion_allowed;
  }
  session->finish_result(result);
  // The lidar's timeout is 200 ms after its last scan: the stop comes in the first cycle that
  // starts past it (a cycle is 100 ms; t_s is the end of the cycle's world step, 100 ms on).
  EXPECT_GE(lidar_stop_s, 10.0);
  EXPECT_LE(lidar_stop_s, 10.0 + 0.2 + 0.1 + 0.1 + 1e-9);
  EXPECT_GE(hog_stop_s, 40.0);
  EXPECT_LE(hog_stop_s, 40.1 + 1e-9);
  EXPECT_TRUE(held_through_lidar);
  EXPECT_TRUE(held_through_hog);
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(result.metrics.fault_contacts, 0u);
  EXPECT_EQ(result.metrics.collisions_robot + result.metrics.collisions_walker, 0u);
  const auto lidar = static_cast<std::size_t>(StopReason::kLidarStale);
  const auto deadline = static_cast<std::size_t>(StopReason::kDeadlineMiss);
  EXPECT_GE(result.stops[lidar], 1u);
  EXPECT_EQ(result.recoveries[lidar], result.stops[lidar]);
  EXPECT_GE(result.stops[deadline], 1u);
  EXPECT_EQ(result.recoveries[deadline], result.stops[deadline]);
  EXPECT_EQ(result.stops[static_cast<std::size_t>(StopReason::kCameraStale)], 0u);
}

// Through the CANopen base: a drive fault, a silent drive and bus-off, each for 2 s. For each,
// the cycles from its start until the supervisor holds the robot for the base and the master
// commands zero, and until the robot stands; then it goes on and reaches the goal.
TEST(SimSession, EachBaseFaultEndsInZeroVelocityAndTheBaseFaultStop) {
  auto session = std::make_unique<SimSession>();
  Config config = repeatable_config();
  config.sim.render_camera = false;
  ASSERT_EQ(config.sim.base_link, SimBaseLinkKind::kCanopen);  // the default
  ASSERT_TRUE(session->init(config));
  auto scenario = test::shipped_scenario("paper_base_faults", 1);
  ASSERT_TRUE(scenario);
  ASSERT_EQ(scenario.value().faults.size(), 3u);
  ASSERT_TRUE(session->begin_run(scenario.value(), 1));
  struct Seen {
    double at_s;
    int cycles_to_stop = -1;      // supervisor's base-fault stop, and zero commanded
    int cycles_to_standing = -1;  // the robot's true speed zero
    drivers::base::BaseStopCause cause = drivers::base::BaseStopCause::kNone;
  };
  Seen seen[] = {{10.0}, {25.0}, {40.0}};
  SimRunResult result;
  session->start_result(result);
  const drivers::base::CanopenBase& master = session->base_link().master();
  for (int c = 0; c < 1200 && !session->world().stats().reached_goal; ++c) {
    const double t = hal::ns_to_s(session->world().now_ns());  // the cycle's start
    session->run_cycle(result);
    const bool held = session->firmware().supervisor().active(StopReason::kBaseFault);
    const drivers::base::BodyTwist& twist = master.commanded_twist();
    const bool zero = twist.vx_mps == 0.0 && twist.vy_mps == 0.0 && twist.omega_radps == 0.0;
    for (Seen& s : seen) {
      if (t < s.at_s - 1e-9 || t > s.at_s + 2.0) continue;
      const int cycle = static_cast<int>(std::lround((t - s.at_s) / 0.1));
      if (s.cycles_to_stop < 0 && held && zero) {
        s.cycles_to_stop = cycle;
        s.cause = master.stop_cause();
      }
      if (s.cycles_to_stop >= 0 && s.cycles_to_standing < 0 &&
          session->world().robot().speed_mps() == 0.0 && session->world().robot().w_radps() == 0.0)
        s.cycles_to_standing = cycle + 1;  // at the end of this cycle's world step
    }
  }
  session->finish_result(result);
  // The drive's EMCY is read in the cycle the fault starts; a silent node misses its second
  // SYNC (and its heartbeat's 150 ms) two cycles on; bus-off comes as an error frame at once.
  EXPECT_EQ(seen[0].cause, drivers::base::BaseStopCause::kDriveFault);
  EXPECT_LE(seen[0].cycles_to_stop, 1);
  EXPECT_EQ(seen[1].cause, drivers::base::BaseStopCause::kHeartbeatLost);
  EXPECT_LE(seen[1].cycles_to_stop, 2);
  EXPECT_EQ(seen[2].cause, drivers::base::BaseStopCause::kBusOff);
  EXPECT_LE(seen[2].cycles_to_stop, 1);
  for (const Seen& s : seen) {
    EXPECT_GE(s.cycles_to_stop, 0) << "at " << s.at_s;
    EXPECT_GE(s.cycles_to_standing, s.cycles_to_stop) << "at " << s.at_s;
    EXPECT_LE(s.cycles_to_standing, s.cycles_to_stop + 4) << "at " << s.at_s;
    std::printf(
        "base fault at %.0f s (%s): stop and zero commanded after %d cycles (%d ms), "
        "robot standing after %d cycles (%d ms)\n",
        s.at_s, drivers::base::to_string(s.cause), s.cycles_to_stop, s.cycles_to_stop * 100,
        s.cycles_to_standing, s.cycles_to_standing * 100);
  }
  EXPECT_TRUE(result.metrics.reached_goal);
  EXPECT_EQ(result.metrics.collisions_robot + result.metrics.collisions_walker, 0u);
  const auto base = static_cast<std::size_t>(StopReason::kBaseFault);
  EXPECT_GE(result.stops[base], 3u);
  EXPECT_EQ(result.recoveries[base], result.stops[base]);
  // A run that ends with the faults on leaves none to the next: its drives are a fresh set.
  session->base_link().set_faults({true, true, true});
  const hal::Status next = session->begin_run(scenario.value(), 2);
  ASSERT_TRUE(next) << next.error().message.c_str();
  EXPECT_EQ(session->base_link().health().state, hal::DeviceState::kOk);
}

}  // namespace
}  // namespace socnav::firmware
