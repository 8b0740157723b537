#pragma once
// A picture of one simulated run: the map, the robot's path (grey where the supervisor held it),
// each person's path, start and goal. Written after the run.
#include "socnav/hal/result.hpp"
#include "socnav/sim/sim_session.hpp"

namespace socnav::firmware {

hal::Status write_run_svg(const char* path, const SimSession& session, const SimRunResult& result);

}  // namespace socnav::firmware
