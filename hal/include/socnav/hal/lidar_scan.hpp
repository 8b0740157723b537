#pragma once
// One complete planar laser scan, as a value with fixed capacity.
#include <array>
#include <cstdint>
#include <limits>

#include "socnav/hal/time.hpp"

namespace socnav::hal {

struct LidarScan {
  // A UST-20LX scan: 270 deg at 0.25 deg is 1081 beams.
  static constexpr std::uint32_t kMaxBeams = 1081;
  // A beam with no echo inside the sensor's range (REP 117 convention).
  static constexpr float kNoReturn = std::numeric_limits<float>::infinity();

  TimeNs stamp_ns = 0;         // host monotonic time of the first beam
  std::uint32_t sequence = 0;  // increases by one per scan the sensor produced
  std::uint32_t beam_count = 0;
  float angle_min_rad = 0.0f;  // angle of beam 0 in the sensor frame, counter-clockwise from +x
  float angle_increment_rad = 0.0f;
  float range_min_m = 0.0f;
  float range_max_m = 0.0f;
  float scan_period_s = 0.0f;  // time for one revolution; beam i is taken i/ARES of it later
  std::array<float, kMaxBeams> ranges_m{};
  std::array<float, kMaxBeams> intensities{};

  float angle_rad(std::uint32_t beam) const {
    return angle_min_rad + angle_increment_rad * static_cast<float>(beam);
  }
  bool has_return(std::uint32_t beam) const {
    const float r = ranges_m[beam];
    return r >= range_min_m && r <= range_max_m;
  }
};

}  // namespace socnav::hal
