#pragma once
// Real-time scheduling for the thread that runs a fixed-deadline loop. On a shared Linux machine
// a deadline is kept only if nothing less important can take the thread's CPU (SCHED_FIFO) and
// none of its memory can be paged out under it (mlockall, which also touches it in now). Asked
// for once, at init, before the loop; without the privilege (CAP_SYS_NICE, or RLIMIT_RTPRIO and
// RLIMIT_MEMLOCK large enough) it is refused with the reason, and the caller decides.
//
// The kernel lets real-time threads run only kernel.sched_rt_runtime_us of every
// kernel.sched_rt_period_us (by default 0.95 s of each second) and then holds them off the CPU
// for the rest: a loop that is busy more than that share stalls for tens of milliseconds once a
// second. realtime_runtime_share() reads it, for the caller to check before asking.
#include "socnav/hal/result.hpp"

namespace socnav::hal {

inline constexpr int kMinRealtimePriority = 1;
inline constexpr int kMaxRealtimePriority = 99;

// The share of each period the kernel lets real-time threads run (read from /proc/sys/kernel):
// 1 with no limit (runtime -1), negative when it could not be read.
double realtime_runtime_share();

// Locks the process's memory and gives the calling thread SCHED_FIFO at `priority` (1..99).
Status enter_realtime(int priority);

}  // namespace socnav::hal
