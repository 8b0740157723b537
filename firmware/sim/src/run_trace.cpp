#include "socnav/sim/run_trace.hpp"

namespace socnav::firmware {

const char* to_string(const TraceAction& action) {
  return action ? planner::to_string(*action) : "idle";
}

}  // namespace socnav::firmware
