#pragma once
// What the control stage did this cycle: the command it sent, and whether its protective field
// held the planner's Go. The plan stage reads it the next cycle (a robot held by someone standing
// close counts as waiting, so it still reaches Avoid); the report and the status read it too.
#include <cstdint>

#include "socnav/hal/base.hpp"

namespace socnav::firmware {

struct ControlStatus {
  hal::VelocityCommand command;
  bool held_by_field = false;
  bool motion_allowed = false;  // the supervisor's word this cycle
  std::uint64_t cycle = 0;
};

}  // namespace socnav::firmware
