#pragma once
// What moves the simulated robot each physics step. By default the world's SimBase applies the
// commands it was handed in memory; a simulator may put drives of its own in its place (the
// CANopen drives behind a simulated bus), which set the robot's target from their joints.
#include "socnav/hal/sim/sim_robot.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::hal::sim {

class BaseActuator {
 public:
  virtual ~BaseActuator() = default;
  // At `now_ns`, before the world moves the robot by `dt_ns`.
  virtual void actuate(TimeNs now_ns, TimeNs dt_ns, SimRobot& robot) = 0;
};

}  // namespace socnav::hal::sim
