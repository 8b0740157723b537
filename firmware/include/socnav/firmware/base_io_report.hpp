#pragma once
// How long the loop spends in the base's driver: its odometry read (sense stage) and its command
// (control stage), timed on the loop's timing clock. Through CANopen that is the bus I/O, the
// heartbeat and fault checks, the kinematics and the odometry; the timing report gives it a line.
#include <algorithm>
#include <cstdint>

#include "socnav/hal/time.hpp"

namespace socnav::firmware {

struct CallTimes {
  std::uint64_t count = 0;
  hal::TimeNs total_ns = 0;
  hal::TimeNs max_ns = 0;

  void add(hal::TimeNs ns) {
    ++count;
    total_ns += ns;
    max_ns = std::max(max_ns, ns);
  }
  double mean_us() const { return count == 0 ? 0.0 : 1e-3 * total_ns / count; }
  double max_us() const { return 1e-3 * max_ns; }
};

struct BaseIoReport {
  CallTimes reads;     // read_odometry and health, in the sense stage
  CallTimes commands;  // command, in the control stage
};

}  // namespace socnav::firmware
