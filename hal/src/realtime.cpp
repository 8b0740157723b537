#include "socnav/hal/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace socnav::hal {
namespace {

bool read_long(const char* path, long& out) {
  std::FILE* in = std::fopen(path, "r");
  if (in == nullptr) return false;
  const bool ok = std::fscanf(in, "%ld", &out) == 1;
  std::fclose(in);
  return ok;
}

}  // namespace

double realtime_runtime_share() {
  long runtime_us = 0, period_us = 0;
  if (!read_long("/proc/sys/kernel/sched_rt_runtime_us", runtime_us)) return -1.0;
  if (runtime_us < 0) return 1.0;  // no limit
  if (!read_long("/proc/sys/kernel/sched_rt_period_us", period_us) || period_us <= 0) return -1.0;
  return static_cast<double>(runtime_us) / static_cast<double>(period_us);
}

Status enter_realtime(int priority) {
  if (priority < kMinRealtimePriority || priority > kMaxRealtimePriority) {
    return Error::make(ErrorCode::kInvalidArgument, "real-time priority %d: expected %d to %d",
                       priority, kMinRealtimePriority, kMaxRealtimePriority);
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return Error::make(ErrorCode::kUnavailable,
                       "locking memory (mlockall): %s (raise RLIMIT_MEMLOCK, "
                       "e.g. 'ulimit -l unlimited', or run with CAP_IPC_LOCK)",
                       std::strerror(errno));
  }
  sched_param param{};
  param.sched_priority = priority;
  // Thread id 0: the calling thread, the one that runs the loop.
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    const int error = errno;
    munlockall();
    return Error::make(ErrorCode::kUnavailable,
                       "SCHED_FIFO at priority %d: %s (raise RLIMIT_RTPRIO, "
                       "e.g. 'ulimit -r 99', or run with CAP_SYS_NICE)",
                       priority, std::strerror(error));
  }
  return Status::success();
}

}  // namespace socnav::hal
