#include "socnav/hal/clock.hpp"

#include <cerrno>
#include <ctime>

namespace socnav::hal {
namespace {

TimeNs read_clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);  // cannot fail for these clock ids on Linux
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

}  // namespace

TimeNs MonotonicClock::now_ns() const {
  return read_clock_ns(CLOCK_MONOTONIC);
}

TimeNs thread_cpu_time_ns() {
  return read_clock_ns(CLOCK_THREAD_CPUTIME_ID);
}

void sleep_until_monotonic_ns(TimeNs deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(deadline_ns % kNsPerS);
  // Absolute sleeps do not drift; a signal only wakes us early, so sleep again.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace socnav::hal
