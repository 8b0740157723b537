#pragma once
// The stages this firmware runs so far. Each is a StageHook the executive calls by the table.
#include "socnav/firmware/motion_target.hpp"
#include "socnav/firmware/navigation.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/firmware/telemetry.hpp"

namespace socnav::firmware {

// sense: copies the latest complete scan, frame and odometry out of the drivers (non-blocking).
class SenseStage final : public StageHook {
 public:
  SenseStage(const RobotIo& io, SensorSnapshot& snapshot) : io_(io), snapshot_(snapshot) {}
  void run(const CycleContext& ctx) override;

 private:
  const RobotIo& io_;
  SensorSnapshot& snapshot_;
};

// plan: plans the global path when a new goal arrives, and says whether to follow it. (The social
// local planner takes this stage over: it will choose Go, Wait or Avoid.)
class PlanStage final : public StageHook {
 public:
  PlanStage(const SensorSnapshot& snapshot, Navigation& navigation, MotionTarget& target,
            hal::EventLog& events)
      : snapshot_(snapshot), navigation_(navigation), target_(target), events_(events) {}
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  Navigation& navigation_;
  MotionTarget& target_;
  hal::EventLog& events_;
};

// control: asks the supervisor whether motion is allowed, runs the path follower when the plan
// says go, clamps to the robot's limits and commands the base every cycle (the base's watchdog
// stops it if commands stop).
class ControlStage final : public StageHook {
 public:
  struct Limits {
    float max_speed_mps = 0.22f;
    float max_yaw_rate_radps = 1.5f;
  };

  ControlStage(const RobotIo& io, const SensorSnapshot& snapshot, const MotionTarget& target,
               Navigation& navigation, Supervisor& supervisor)
      : io_(io),
        snapshot_(snapshot),
        target_(target),
        navigation_(navigation),
        supervisor_(supervisor) {}
  void set_limits(const Limits& limits) { limits_ = limits; }
  void run(const CycleContext& ctx) override;

  const hal::VelocityCommand& last_command() const { return last_command_; }

 private:
  const RobotIo& io_;
  const SensorSnapshot& snapshot_;
  const MotionTarget& target_;
  Navigation& navigation_;
  Supervisor& supervisor_;
  Limits limits_;
  hal::VelocityCommand last_command_;
};

// report: appends the cycle's state to the telemetry history.
class ReportStage final : public StageHook {
 public:
  ReportStage(const SensorSnapshot& snapshot, const ControlStage& control,
              const Supervisor& supervisor, TelemetryHistory& history)
      : snapshot_(snapshot), control_(control), supervisor_(supervisor), history_(history) {}
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  const ControlStage& control_;
  const Supervisor& supervisor_;
  TelemetryHistory& history_;
};

}  // namespace socnav::firmware
