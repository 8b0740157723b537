#include "socnav/firmware/realtime_start.hpp"

#include <cstdio>

#include "socnav/hal/realtime.hpp"

namespace socnav::firmware {

bool enter_realtime_if_asked(const char* program, const Config& config) {
  if (config.loop.realtime_priority == 0) return true;
  // The planner spends the cycle up to loop.plan_margin_us before its end, and the control and
  // report stages run in that margin: it is the only idle time of the loop. If it is less than
  // what the kernel keeps back from real-time threads, the loop is held off the CPU for tens of
  // milliseconds once a second.
  const double share = hal::realtime_runtime_share();
  const double idle_share = static_cast<double>(config.loop.plan_margin_us) / config.loop.period_us;
  if (share > 0.0 && share < 1.0 && idle_share <= 1.0 - share) {
    std::fprintf(stderr,
                 "%s: not starting: under SCHED_FIFO the kernel holds real-time threads off the "
                 "CPU once they have run %.1f %% of a second (kernel.sched_rt_runtime_us), and "
                 "loop.plan_margin_us = %u leaves only %.1f %% of each cycle idle: raise it above "
                 "%.0f us, or set kernel.sched_rt_runtime_us to -1\n",
                 program, 100.0 * share, config.loop.plan_margin_us, 100.0 * idle_share,
                 (1.0 - share) * config.loop.period_us);
    return false;
  }
  if (auto status = hal::enter_realtime(static_cast<int>(config.loop.realtime_priority)); !status) {
    std::fprintf(stderr, "%s: not starting: loop.realtime_priority: %s\n", program,
                 status.error().message.c_str());
    return false;
  }
  std::printf("%s: SCHED_FIFO at priority %u, memory locked\n", program,
              config.loop.realtime_priority);
  return true;
}

}  // namespace socnav::firmware
