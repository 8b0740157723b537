#pragma once
// What the sense stage read this cycle: the latest scan, frame and odometry, and their freshness.
// Later stages read it; only the sense stage writes it.
#include "socnav/firmware/supervisor.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::firmware {

struct SensorSnapshot {
  hal::LidarScan scan;
  hal::RgbdFrame frame;
  hal::Odometry odometry;
  SensorStatus status;
  bool scan_is_new = false;
  bool frame_is_new = false;
  bool odometry_is_new = false;
  std::uint64_t scans_received = 0;
  std::uint64_t frames_received = 0;
};

}  // namespace socnav::firmware
