// The CANopen master of the base against three simulated CiA 402 drives over a socketpair bus:
// bring-up, the cycle, odometry, and the stop on each fault.
#include "socnav/drivers/base/canopen_base.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "socnav/drivers/base/sim/simulated_drive_set.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/sim/virtual_clock.hpp"

namespace socnav::drivers::base {
namespace {

constexpr hal::TimeNs kMs = hal::kNsPerMs;
constexpr hal::TimeNs kCycle = 100 * kMs;
constexpr hal::TimeNs kStep = 5 * kMs;

// The loop, the master and the drives on one virtual clock; the truth is the body's motion
// integrated from the drives' own velocities at the physics step.
class BaseBench {
 public:
  BaseBench() {
    EXPECT_TRUE(CanPort::open_pair(master_end_, drive_end_));
    drives.power_on(drive_end_, config.nodes);
  }

  hal::Status open() { return base.open(master_end_, config); }

  // Both ends in turn, 1 ms of time a turn, until the master is done or fails.
  CanopenBase::BringUp bring_up() {
    if (!open()) return CanopenBase::BringUp::kFailed;
    hal::TimeNs reached_ns = 0;
    const CanopenBase::BringUp step =
        sim::bring_up_against(base, drives, clock.now_ns(), kMs, reached_ns);
    clock.reset(reached_ns);  // the loop's clock goes on from there
    if (step == CanopenBase::BringUp::kDone) base.begin_operation();
    return step;
  }

  // One loop cycle: sense (odometry), control (the command, when given), then the bus and the
  // drives for a period.
  void cycle(const hal::VelocityCommand* cmd) {
    read = base.read_odometry(odometry);
    if (cmd != nullptr) result = base.command(*cmd);
    for (hal::TimeNs t = 0; t < kCycle; t += kStep) {
      drives.service(clock.now_ns());
      drives.advance(kStep);
      integrate_truth(kStep);
      clock.advance(kStep);
    }
  }
  void run(double vx, double vy, double wz, int cycles) {
    for (int k = 0; k < cycles; ++k) {
      const hal::VelocityCommand cmd{static_cast<float>(vx), static_cast<float>(vy),
                                     static_cast<float>(wz), clock.now_ns()};
      cycle(&cmd);
    }
  }

  // The drives' end of the bus, for frames no drive would send.
  CanPort& drive_side() { return drive_end_; }

  double wheel_speed(std::size_t k) const {
    return drives.drive(k).velocity() / config.counts_per_rad;
  }
  bool drives_at_rest() const {
    for (std::size_t k = 0; k < 3; ++k) {
      if (drives.drive(k).velocity() != 0.0) return false;
    }
    return true;
  }

  hal::sim::VirtualClock clock;
  CanopenBaseConfig config;
  sim::SimulatedDriveSet drives;
  CanopenBase base{clock};
  hal::Odometry odometry;
  hal::ReadResult read = hal::ReadResult::kUnavailable;
  hal::CommandResult result = hal::CommandResult::kSent;
  double true_x = 0.0, true_y = 0.0, true_yaw = 0.0;

 private:
  void integrate_truth(hal::TimeNs dt_ns) {
    const double dt = hal::ns_to_s(dt_ns);
    const double phi = drives.drive(2).position() / config.counts_per_rad;
    const BodyTwist t =
        body_twist(config.geometry, {wheel_speed(0), wheel_speed(1), wheel_speed(2)}, phi);
    true_x += (std::cos(true_yaw) * t.vx_mps - std::sin(true_yaw) * t.vy_mps) * dt;
    true_y += (std::sin(true_yaw) * t.vx_mps + std::cos(true_yaw) * t.vy_mps) * dt;
    true_yaw += t.omega_radps * dt;
  }

  CanPort master_end_, drive_end_;
};

TEST(CanopenBase, BringUpTakesEveryDriveToOperationEnabled) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone) << bench.base.bring_up_error().c_str();
  for (std::size_t k = 0; k < 3; ++k) {
    const sim::SimulatedDrive& d = bench.drives.drive(k);
    EXPECT_EQ(d.nmt(), NmtState::kOperational);
    EXPECT_EQ(d.state(), DriveState::kOperationEnabled);
    EXPECT_EQ(bench.base.node(static_cast<Joint>(k)).state, DriveState::kOperationEnabled);
  }
  EXPECT_TRUE(bench.base.operational());
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);
  // Three SDO set-ups of 27 requests, one in flight at a time: well inside a second.
  EXPECT_LT(bench.clock.now_ns(), 200 * kMs);
  // To the drives: NMT reset, 3 x 27 SDO requests (26 writes, the mode read back), NMT start,
  // then four rounds of three RPDOs and a SYNC: controlwords 0x00 (the states not yet known),
  // 0x06, 0x07, 0x0F.
  EXPECT_EQ(bench.drives.frames_in(), 1u + 81u + 1u + 4u * 4u);
  EXPECT_EQ(bench.base.syncs(), 4u);
  EXPECT_EQ(bench.base.node(Joint::kRoll).controlword, kControlEnableOperation);
}

TEST(CanopenBase, NothingMovesBeforeTheBringUp) {
  BaseBench bench;
  ASSERT_TRUE(bench.open());
  EXPECT_EQ(bench.base.command({0.2f, 0.0f, 0.0f, 0}), hal::CommandResult::kRejected);
  hal::Odometry o;
  EXPECT_EQ(bench.base.read_odometry(o), hal::ReadResult::kUnavailable);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kNotStarted);
}

TEST(CanopenBase, ABaseWithoutACasterOffsetOrWithTwiceTheSameNodeIsRefused) {
  BaseBench bench;
  bench.config.geometry.caster_offset_m = 0.0;
  hal::Status no_offset = bench.open();
  ASSERT_FALSE(no_offset);
  EXPECT_NE(no_offset.error().message.view().find("caster offset"), std::string::npos);
  bench.config = CanopenBaseConfig{};
  bench.config.nodes = {1, 2, 1};
  hal::Status twice = bench.open();
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.view().find("node id 1 is given to two joints"),
            std::string::npos);
}

TEST(CanopenBase, ForwardMotionGoesOutAsEqualWheelRatesAndComesBackAsOdometry) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 30);
  EXPECT_NEAR(bench.wheel_speed(0), 0.2 / 0.0445, 1e-3);
  EXPECT_NEAR(bench.wheel_speed(1), 0.2 / 0.0445, 1e-3);
  EXPECT_NEAR(bench.wheel_speed(2), 0.0, 1e-9);
  EXPECT_EQ(bench.read, hal::ReadResult::kNew);
  // The odometry read at a cycle's start is the pose then (sampled a cycle ago, carried on).
  EXPECT_NEAR(bench.odometry.x_m, bench.true_x - 0.2 * 0.1, 2e-3);
  EXPECT_NEAR(bench.true_x, 0.2 * 2.9, 0.05);
  EXPECT_NEAR(bench.odometry.vx_mps, 0.2, 1e-3);
}

TEST(CanopenBase, TurningAndSideStepsFollowTheTwistThroughTheRollJoint) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.15, 0.0, 0.5, 40);  // an arc of radius 0.3 m
  bench.run(0.0, 0.1, 0.0, 30);   // then sideways, which only the roll joint allows
  const hal::Odometry& o = bench.odometry;
  // The odometry, from the drives' counts alone, follows the truth to centimetres.
  EXPECT_NEAR(o.x_m, bench.true_x, 0.03);
  EXPECT_NEAR(o.y_m, bench.true_y, 0.03);
  EXPECT_NEAR(std::remainder(o.yaw_rad - bench.true_yaw, 2 * M_PI), 0.0, 0.05);
  EXPECT_NEAR(o.vy_mps, 0.1, 0.01);
  EXPECT_NEAR(o.vx_mps, 0.0, 0.01);
}

// Brought up again on the same bus (the next run, a restarted controller), the base starts
// afresh: the drives are enabled again after their reset, whatever TPDOs of the session before
// were still queued, and the first stop sends no motion, whatever that session last drove at.
TEST(CanopenBase, ABringUpAgainEnablesTheDrivesAfreshAndStartsFromRest) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  ASSERT_GT(bench.wheel_speed(0), 1.0);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone) << bench.base.bring_up_error().c_str();
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(bench.drives.drive(k).state(), DriveState::kOperationEnabled) << k;
  }
  const hal::VelocityCommand stop = hal::VelocityCommand::stop(bench.clock.now_ns());
  bench.cycle(&stop);
  EXPECT_EQ(bench.base.commanded_twist().vx_mps, 0.0);
  EXPECT_TRUE(bench.drives_at_rest());
  bench.run(0.2, 0.0, 0.0, 10);
  EXPECT_NEAR(bench.wheel_speed(0), 0.2 / 0.0445, 1e-3);
}

TEST(CanopenBase, TheWatchdogStopsTheDrivesWhenCommandsStop) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  const hal::TimeNs last_command = bench.clock.now_ns() - kCycle;
  int cycles = 0;
  while (bench.base.stop_cause() != BaseStopCause::kCommandTimeout && cycles < 20) {
    bench.cycle(nullptr);  // the loop reads but commands nothing
    ++cycles;
  }
  // Timeout 200 ms, two cycles: the second read without a command quick-stops the drives.
  EXPECT_EQ(cycles, 2);
  EXPECT_EQ(bench.base.watchdog_stops(), 1u);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);  // a reaction, not a fault
  // The quick stop went out at that read; the drives are at rest within its cycle.
  EXPECT_TRUE(bench.drives_at_rest());
  EXPECT_EQ(bench.clock.now_ns() - last_command, 3 * kCycle);
  // Commands again: the drives come back through the 402 states and move.
  bench.run(0.2, 0.0, 0.0, 10);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kNone);
  EXPECT_GT(bench.wheel_speed(0), 4.0);
}

TEST(CanopenBase, ADriveFaultStopsTheBaseWithinACycleAndClearsByAFaultReset) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  bench.drives.raise_fault(1, 0x2310);  // left wheel: over-current
  bench.run(0.2, 0.0, 0.0, 1);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kDriveFault);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kFault);
  EXPECT_EQ(bench.base.health().last_error_code, 0x2310);
  EXPECT_EQ(bench.result, hal::CommandResult::kRejected);
  EXPECT_EQ(bench.base.commanded_rates().right_radps, 0.0);
  bench.run(0.2, 0.0, 0.0, 2);
  EXPECT_TRUE(bench.drives_at_rest());
  EXPECT_EQ(bench.drives.drive(0).state(), DriveState::kQuickStopActive);
  // While the cause lasts, resets do not take; once it is gone, one does.
  bench.run(0.2, 0.0, 0.0, 15);
  EXPECT_EQ(bench.drives.drive(1).state(), DriveState::kFault);
  bench.drives.clear_fault(1);
  bench.run(0.2, 0.0, 0.0, 20);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kNone);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);
  EXPECT_GT(bench.wheel_speed(1), 4.0);
  EXPECT_EQ(bench.base.node(Joint::kLeftWheel).faults, 1u);
}

TEST(CanopenBase, ANodeThatFallsSilentStopsTheBase) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  bench.drives.set_silent(2, true);  // the roll drive's frames stop
  int cycles = 0;
  while (bench.base.health().ok() && cycles < 10) {
    bench.run(0.2, 0.0, 0.0, 1);
    ++cycles;
  }
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kDisconnected);
  EXPECT_LE(cycles, 3);
  bench.run(0.2, 0.0, 0.0, 2);
  EXPECT_TRUE(bench.drives_at_rest());  // it still hears the quick stop
  bench.run(0.2, 0.0, 0.0, 5);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kHeartbeatLost);
  EXPECT_EQ(bench.base.heartbeats().node(3)->misses, 1u);
  bench.drives.set_silent(2, false);
  bench.run(0.2, 0.0, 0.0, 10);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);
}

TEST(CanopenBase, ANodeThatBootsAgainIsConfiguredAgainInTheLoop) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  const double x_before = bench.odometry.x_m;
  bench.drives.reboot(0);  // the right wheel's drive browns out
  bench.run(0.2, 0.0, 0.0, 1);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kNodeRebooted);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kFault);
  EXPECT_EQ(bench.result, hal::CommandResult::kRejected);
  // Its 27 requests, one a cycle, then its start and the 402 states again.
  int cycles = 1;
  while (!bench.base.health().ok() && cycles < 60) {
    bench.run(0.2, 0.0, 0.0, 1);
    ++cycles;
  }
  EXPECT_EQ(bench.base.reconfigurations(), 1u);
  EXPECT_EQ(bench.drives.drive(0).nmt(), NmtState::kOperational);
  EXPECT_LE(cycles, 34);
  bench.run(0.2, 0.0, 0.0, 10);
  EXPECT_NEAR(bench.wheel_speed(0), 0.2 / 0.0445, 1e-3);
  // The odometry went on from where it was. What the base rolled while the node was down (the
  // others' quick stop, about 2 cm here) is lost: no complete set of counts came meanwhile.
  EXPECT_GT(bench.odometry.x_m, x_before);
  EXPECT_NEAR(bench.odometry.x_m, bench.true_x - 0.2 * 0.1, 0.03);
}

TEST(CanopenBase, BusOffStopsTheBaseUntilTheControllerRestarts) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  bench.drives.set_bus_off(true);
  bench.run(0.2, 0.0, 0.0, 1);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kBusOff);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kDisconnected);
  bench.run(0.2, 0.0, 0.0, 5);
  EXPECT_TRUE(bench.drives_at_rest());  // their own comm-loss stop: no SYNC came through
  bench.drives.set_bus_off(false);
  bench.run(0.2, 0.0, 0.0, 10);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);
  EXPECT_GT(bench.wheel_speed(0), 4.0);
}

TEST(CanopenBase, AnSdoAbortAtSetUpNamesTheNodeTheObjectAndTheReason) {
  BaseBench bench;
  bench.drives.refuse_writes(1, 0x6060, 0x06090030);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kFailed);
  EXPECT_STREQ(bench.base.bring_up_error().c_str(),
               "node 2: SDO write 0x6060:00 aborted: invalid value for parameter (0x06090030)");
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kFault);
}

TEST(CanopenBase, ADriveThatDoesNotTakeTheModeIsNamed) {
  BaseBench bench;
  bench.config.mode = kModeProfileVelocity;
  // It acknowledges the write and keeps its own mode: the read-back of 0x6061 catches it.
  bench.drives.ignore_writes(0, 0x6060);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kFailed);
  EXPECT_STREQ(bench.base.bring_up_error().c_str(), "node 1: 0x6061:00 reads 0, not 3 as set");
}

TEST(CanopenBase, ANodeThatNeverBootsIsNamedAfterTheBootTimeout) {
  BaseBench bench;
  bench.drives.set_never_boots(2, true);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kFailed);
  EXPECT_STREQ(bench.base.bring_up_error().c_str(), "node 3: no boot-up within 2.0 s");
  EXPECT_GT(bench.clock.now_ns(), 2000 * kMs);
  EXPECT_LT(bench.clock.now_ns(), 2010 * kMs);
}

TEST(CanopenBase, ASlowNodeStillComesUp) {
  BaseBench bench;
  bench.drives.set_reply_delay(0, 20 * kMs);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone) << bench.base.bring_up_error().c_str();
  bench.run(0.2, 0.0, 0.0, 20);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk);
  EXPECT_NEAR(bench.wheel_speed(0), 0.2 / 0.0445, 1e-3);
  // Later than two SYNCs: the first gap in its feedback stops the base.
  bench.drives.set_reply_delay(0, 250 * kMs);
  bool caught = false;
  for (int k = 0; k < 4 && !caught; ++k) {
    bench.run(0.2, 0.0, 0.0, 1);
    caught = bench.base.stop_cause() == BaseStopCause::kNoFeedback &&
             bench.base.health().state == hal::DeviceState::kDisconnected &&
             bench.base.commanded_rates().right_radps == 0.0;
  }
  EXPECT_TRUE(caught);
}

TEST(CanopenBase, ANodeSlowerThanTheSdoTimeoutIsNamed) {
  BaseBench bench;
  bench.drives.set_reply_delay(1, 150 * kMs);
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kFailed);
  EXPECT_STREQ(bench.base.bring_up_error().c_str(),
               "node 2: SDO write 0x1017:00: no reply within the SDO timeout");
}

TEST(CanopenBase, TheCycleDoesNotTouchTheHeap) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  const hal::alloc::Scope scope;
  bench.run(0.2, 0.0, 0.3, 500);
  bench.drives.raise_fault(0, 0x2310);
  bench.run(0.2, 0.0, 0.3, 20);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace socnav::drivers::base

namespace socnav::drivers::base {
namespace {

TEST(CanopenBase, AWarningEmcyStopsTheBaseForACycleAndNoLonger) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  bench.run(0.2, 0.0, 0.0, 20);
  // A temperature warning (0x4210) from the roll drive, which stays enabled.
  Emergency warning;
  warning.node = 3;
  warning.error_code = 0x4210;
  ASSERT_TRUE(bench.drive_side().send(emergency_frame(warning)));
  bench.run(0.2, 0.0, 0.0, 1);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kDriveFault);  // at once, to be safe
  bench.run(0.2, 0.0, 0.0, 6);
  EXPECT_EQ(bench.base.stop_cause(), BaseStopCause::kNone);    // its statusword shows no fault
  EXPECT_EQ(bench.base.node(Joint::kRoll).emcy_code, 0x4210);  // still reported
  EXPECT_GT(bench.wheel_speed(0), 4.0);
}

// Frames the drives would never send, at random among the real ones: nothing crashes, nothing
// allocates, no drive moves while the master sees a fault, and the base comes back after.
TEST(CanopenBase, RandomFramesOnTheBusEndInASafeStateAndTheBaseRecovers) {
  BaseBench bench;
  ASSERT_EQ(bench.bring_up(), CanopenBase::BringUp::kDone);
  hal::Random random(7);
  const hal::alloc::Scope scope;
  constexpr std::uint32_t kBases[] = {0x000, 0x080, 0x180, 0x280, 0x580, 0x700, 0x7FF};
  int stopped = 0;
  for (int cycle = 0; cycle < 400; ++cycle) {
    for (int k = 0; k < 8; ++k) {
      CanFrame f;
      f.id = kBases[random.below(7)] + random.below(5);
      if (random.below(16) == 0) f.id |= kCanErrorFlag;
      f.dlc = static_cast<std::uint8_t>(random.below(10));  // 9: malformed
      for (std::uint8_t& b : f.data) b = static_cast<std::uint8_t>(random.below(256));
      (void)bench.drive_side().send(f);
    }
    bench.run(0.2, 0.0, 0.2, 1);
    if (bench.base.stop_cause() != BaseStopCause::kNone) {
      ++stopped;
      EXPECT_EQ(bench.base.commanded_rates().right_radps, 0.0) << "cycle " << cycle;
    }
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GT(stopped, 0);  // the storm did stop the base
  EXPECT_GT(bench.base.bus_errors(), 0u);
  // The storm over, the base comes back: faults reset, nodes reconfigured, bus restarted.
  bench.drives.set_bus_off(true);  // its error frame, then the restart's, to clear a random one
  bench.drives.set_bus_off(false);
  for (int k = 0; k < 200 && !bench.base.health().ok(); ++k) bench.run(0.2, 0.0, 0.0, 1);
  EXPECT_EQ(bench.base.health().state, hal::DeviceState::kOk) << to_string(bench.base.stop_cause());
}

}  // namespace
}  // namespace socnav::drivers::base
