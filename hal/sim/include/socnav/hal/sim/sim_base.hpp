#pragma once
// The simulated omni-base: takes velocity commands for the simulated robot, stops it by itself
// when commands stop arriving (the drive's watchdog), reports odometry, and can play a dead node.
#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/sim/odometry_drift.hpp"
#include "socnav/hal/sim/sim_robot.hpp"

namespace socnav::hal::sim {

class SimBase final : public Base {
 public:
  // `robot` and `clock` outlive the base (both are members of the same SimWorld).
  SimBase(SimRobot& robot, const Clock& clock) : robot_(robot), clock_(clock) {}

  // A new run: the odometry starts at the robot's pose (as a base switched on where it stands)
  // and strays from it by `drift`.
  void reset(TimeNs command_timeout_ns, const OdometryDrift& drift = {}, std::uint64_t seed = 1);
  // Called by the world each physics step: applies the command in force or the watchdog stop.
  void apply(TimeNs now_ns);
  // Called by the world after each physics step that moved the robot from `from` to `to`.
  void roll(const RobotPose& from, const RobotPose& to);
  // A dead node: commands are rejected, the drive stops on its own, no odometry.
  void set_dead(bool dead) { dead_ = dead; }

  CommandResult command(const VelocityCommand& cmd) override;
  CommandResult stop(TimeNs now_ns) override;
  ReadResult read_odometry(Odometry& out) override;
  DeviceHealth health() const override;

  const VelocityCommand& last_command() const { return last_command_; }
  std::uint32_t watchdog_stops() const { return watchdog_stops_; }
  std::uint32_t commands_received() const { return commands_received_; }

 private:
  SimRobot& robot_;
  const Clock& clock_;
  TimeNs command_timeout_ns_ = 0;
  VelocityCommand last_command_;
  bool has_command_ = false;
  bool watchdog_tripped_ = false;
  std::uint32_t watchdog_stops_ = 0;
  std::uint32_t commands_received_ = 0;
  std::uint32_t odometry_sequence_ = 0;
  OdometryDrift drift_;
  Random slip_{1};
  RobotPose odometry_;  // what the wheels say
  bool dead_ = false;
};

}  // namespace socnav::hal::sim
