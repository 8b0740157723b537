#pragma once
// How the firmware's commands reach the simulated robot. `direct`: the world's SimBase, in
// memory. `canopen` (the default): the real CANopen master (drivers/base) on one end of a
// socketpair bus and three simulated CiA 402 drives on the other, whose joints move the robot
// through the twin-caster kinematics; the loop's odometry is the master's, from the drives'
// counts, not the world's truth. So simulation runs the same frames, bring-up, watchdogs and
// fault stops as the robot, as the lidar does through SCIP.
#include "socnav/drivers/base/can_port.hpp"
#include "socnav/drivers/base/canopen_base.hpp"
#include "socnav/drivers/base/sim/simulated_drive_set.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/sim/base_actuator.hpp"
#include "socnav/hal/sim/sim_world.hpp"

namespace socnav::firmware {

// The base's faults a scenario has on at a moment.
struct BaseFaults {
  bool drive_fault = false;
  bool heartbeat_loss = false;
  bool bus_off = false;
  bool any() const { return drive_fault || heartbeat_loss || bus_off; }
};

class SimBaseLink final : public hal::Base, public hal::sim::BaseActuator {
 public:
  explicit SimBaseLink(hal::sim::SimWorld& world) : world_(world), master_(world.clock()) {}

  void init(bool through_canopen, const drivers::base::CanopenBaseConfig& config);
  // For each run, once the world is loaded: a fresh bus, the drives powered on, and the
  // master's bring-up to operation enabled before the first cycle (as the robot brings its base
  // up before it drives). It needs no simulated time, only both ends serviced in turn; its
  // timeouts run on a clock of their own.
  hal::Status begin_run();
  // Turns each fault on or off as it changes: at the drives through CANopen, as a dead base node
  // in memory.
  void set_faults(const BaseFaults& faults);

  hal::CommandResult command(const hal::VelocityCommand& cmd) override;
  hal::CommandResult stop(hal::TimeNs now_ns) override;
  hal::ReadResult read_odometry(hal::Odometry& out) override;
  hal::DeviceHealth health() const override;

  // The drives' joints set the robot's target each physics step.
  void actuate(hal::TimeNs now_ns, hal::TimeNs dt_ns, hal::sim::SimRobot& robot) override;

  bool through_canopen() const { return through_canopen_; }
  const drivers::base::CanopenBase& master() const { return master_; }
  drivers::base::sim::SimulatedDriveSet& drives() { return drives_; }  // for fault injection

 private:
  hal::sim::SimWorld& world_;
  bool through_canopen_ = true;
  drivers::base::CanopenBaseConfig config_;
  drivers::base::CanPort master_end_, drive_end_;
  drivers::base::CanopenBase master_;
  drivers::base::sim::SimulatedDriveSet drives_;
  BaseFaults faults_;
};

}  // namespace socnav::firmware
