#pragma once
// What a SCIP 2.0 sensor says about itself: the VV (version), PP (parameters) and II (state)
// replies, lines of "KEY:VALUE;S" whose checksum S covers "KEY:VALUE" only.
#include <cstdint>
#include <string_view>

#include "socnav/drivers/hokuyo/scip_reply.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::drivers::hokuyo {

using InfoText = hal::FixedString<64>;

struct SensorVersion {  // VV
  InfoText vendor, product, firmware, protocol, serial;
};

struct SensorParameters {  // PP
  InfoText model;
  std::uint32_t min_range_mm = 0;  // DMIN
  std::uint32_t max_range_mm = 0;  // DMAX
  std::uint32_t resolution = 0;    // ARES: steps in a full turn
  std::uint32_t first_step = 0;    // AMIN
  std::uint32_t last_step = 0;     // AMAX
  std::uint32_t front_step = 0;    // AFRT: the step pointing forward
  std::uint32_t scan_rpm = 0;      // SCAN

  // angle(step) = (step - AFRT) * 2 pi / ARES, counter-clockwise from the front.
  double step_angle_rad(std::uint32_t step) const;
  double scan_period_s() const { return scan_rpm == 0 ? 0.0 : 60.0 / scan_rpm; }
};

struct SensorState {  // II
  InfoText model, laser, motor_speed, measuring_mode, bit_rate, time, status;
};

// Splits a "KEY:VALUE;S" line; false when it is not one or its checksum fails.
bool parse_info_line(std::string_view line, std::string_view& key, std::string_view& value);

hal::Status parse_version(const ScipReply& reply, SensorVersion& out);
// Also checks that the parameters make a sensor (steps ordered, ranges ordered, ARES > 0).
hal::Status parse_parameters(const ScipReply& reply, SensorParameters& out);
hal::Status parse_state(const ScipReply& reply, SensorState& out);

}  // namespace socnav::drivers::hokuyo
