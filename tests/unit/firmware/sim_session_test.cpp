#include "socnav/firmware/sim_session.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/sim/scenario.hpp"

namespace socnav::firmware {
namespace {

// The empty loop (sense, control, report) on the simulated HAL touches no heap: the firmware
// counts its own cycles, the session counts the world's steps, and the test counts both at once.
TEST(SimSession, TenThousandCyclesWithoutAHeapAllocation) {
  auto session = std::make_unique<SimSession>();
  Config config;
  config.sim.render_camera = false;  // the people list is still made; keeps qemu runs short
  ASSERT_TRUE(session->init(config));
  auto scenario = hal::sim::make_scenario("paper", 7);
  ASSERT_TRUE(scenario);
  SimRunResult result;
  const hal::alloc::Scope scope;
  ASSERT_TRUE(session->run(scenario.value(), 7, 10'000, result));
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(result.cycles, 10'000u);
  const LoopStats& loop = session->firmware().executive().loop_stats();
  EXPECT_EQ(loop.cycles, 10'000u);
  EXPECT_EQ(loop.heap_allocations_after_init, 0u);
  EXPECT_EQ(session->world_heap_allocations(), 0u);
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kSense).count(), 10'000u);
  EXPECT_EQ(session->firmware().executive().stage_stats(StageId::kSense).allocations(), 0u);
  // The sense stage saw the sensors' rates: one new scan per cycle, and the supervisor never
  // found a sensor stale (those checks run on the virtual clock; a deadline miss, which depends
  // on how loaded the host is, is not asserted on here).
  EXPECT_EQ(session->firmware().snapshot().scans_received, 10'000u);
  const Supervisor& supervisor = session->firmware().supervisor();
  EXPECT_EQ(supervisor.stop_count(StopReason::kLidarStale), 0u);
  EXPECT_EQ(supervisor.stop_count(StopReason::kOdometryStale), 0u);
  EXPECT_EQ(supervisor.stop_count(StopReason::kBaseFault), 0u);
}

TEST(SimSession, WithoutAPlannerTheRobotHoldsStill) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(Config{}));
  auto scenario = hal::sim::make_scenario("paper", 3);
  SimRunResult result;
  ASSERT_TRUE(session->run(scenario.value(), 3, 50, result));
  EXPECT_EQ(result.path_length_m, 0.0);
  EXPECT_FALSE(result.reached_goal);
  EXPECT_TRUE(session->firmware().telemetry().newest().motion_allowed);
  EXPECT_EQ(session->firmware().telemetry().newest().vx_cmd_mps, 0.0f);
}

TEST(SimSession, AStalledLidarMakesTheSupervisorHoldTheRobot) {
  auto session = std::make_unique<SimSession>();
  ASSERT_TRUE(session->init(Config{}));
  auto scenario = hal::sim::make_scenario("empty", 1);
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
