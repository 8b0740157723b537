#pragma once
// The supervisor's settings, as the configuration file gives them (supervisor.*) and as the
// supervisor uses them: one struct, in the file's units.
#include <cstdint>

namespace socnav::firmware {

struct SupervisorConfig {
  std::uint32_t lidar_timeout_ms = 200;   // 8 scans at 40 Hz
  std::uint32_t camera_timeout_ms = 500;  // 15 frames at 30 Hz
  std::uint32_t odometry_timeout_ms = 200;
  bool camera_required = false;  // without it, people are tracked by laser alone
  std::uint32_t recovery_cycles = 3;
};

}  // namespace socnav::firmware
