#pragma once
// A planar lidar. Drivers read whatever the device sent without blocking and keep the latest
// complete scan; the loop copies it out once per cycle.
#include "socnav/hal/device_health.hpp"
#include "socnav/hal/lidar_scan.hpp"

namespace socnav::hal {

class Lidar {
 public:
  virtual ~Lidar() = default;
  // Non-blocking: services the device link, then copies the latest complete scan into `out` if it
  // is newer than the one returned by the previous call.
  virtual ReadResult read_latest(LidarScan& out) = 0;
  virtual DeviceHealth health() const = 0;
};

}  // namespace socnav::hal
