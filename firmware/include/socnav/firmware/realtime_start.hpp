#pragma once
// The last step of a real-time program's set-up (socnav_fw, socnav_sim --realtime): with
// loop.realtime_priority set, the loop's thread goes under SCHED_FIFO with its memory locked.
#include "socnav/firmware/config.hpp"

namespace socnav::firmware {

// True when the loop may start: no priority asked for, or granted. Otherwise prints why, as
// `program`, and returns false.
bool enter_realtime_if_asked(const char* program, const Config& config);

}  // namespace socnav::firmware
