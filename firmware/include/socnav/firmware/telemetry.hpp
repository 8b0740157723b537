#pragma once
// A fixed history of the robot's state, one sample per report-stage run, for the run summary and
// the pictures. When full it keeps the newest samples and counts what it dropped.
#include <cstdint>

#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::firmware {

struct TelemetrySample {
  hal::TimeNs world_ns = 0;
  float x_m = 0.0f;
  float y_m = 0.0f;
  float yaw_rad = 0.0f;
  float vx_cmd_mps = 0.0f;
  float wz_cmd_radps = 0.0f;
  bool motion_allowed = false;
};

// 8192 samples: 13.6 minutes at 10 Hz.
using TelemetryHistory = hal::RingBuffer<TelemetrySample, 8192>;

}  // namespace socnav::firmware
