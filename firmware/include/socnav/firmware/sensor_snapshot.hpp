#pragma once
// What the sense stage read this cycle: the latest scan, frame, camera people and odometry, and
// their freshness. Later stages read it; only the sense stage writes it, but for the map pose
// and the lost flag, which the localise stage moves when it corrects the map frame.
#include "socnav/firmware/camera_people.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::firmware {

struct SensorSnapshot {
  hal::LidarScan scan;
  hal::RgbdFrame frame;
  hal::DetectedPeople detected;  // the detector's newest, as it gave them
  CameraPeople camera_people;    // the same in the lidar's frame, valid while fresh
  hal::Odometry odometry_raw;    // as the base reports it, in its odometry frame
  hal::Odometry odometry;        // the robot's pose in the map (MapFrame), the one stages use
  SensorStatus status;
  bool scan_is_new = false;
  bool frame_is_new = false;
  bool odometry_is_new = false;
  std::uint64_t scans_received = 0;
  std::uint64_t frames_received = 0;
};

}  // namespace socnav::firmware
