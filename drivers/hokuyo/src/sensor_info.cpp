#include "socnav/drivers/hokuyo/sensor_info.hpp"

#include <numbers>

#include "socnav/drivers/hokuyo/scip_codec.hpp"
#include "socnav/hal/lidar_scan.hpp"

namespace socnav::drivers::hokuyo {
namespace {

using hal::Error;
using hal::ErrorCode;

// Visits each "KEY:VALUE" of an info reply; an error names the first bad line.
template <typename Visit>
hal::Status each_info_line(const ScipReply& reply, const char* command, Visit&& visit) {
  if (!reply.status_is("00")) {
    return Error::make(ErrorCode::kParseError, "%s: status '%.*s'%s", command,
                       static_cast<int>(reply.status.size()), reply.status.data(),
                       reply.status_checksum_ok ? "" : " (bad checksum)");
  }
  for (std::uint32_t i = 0; i < reply.line_count; ++i) {
    std::string_view key, value;
    if (!parse_info_line(reply.lines[i], key, value)) {
      return Error::make(ErrorCode::kParseError, "%s: line %u '%.*s' is not KEY:VALUE;sum", command,
                         i + 1, static_cast<int>(reply.lines[i].size()), reply.lines[i].data());
    }
    visit(key, value);
  }
  return hal::Status::success();
}

bool decimal(std::string_view text, std::uint32_t& out) {
  if (text.empty() || text.size() > 9) return false;
  std::uint32_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::uint32_t>(c - '0');
  }
  out = v;
  return true;
}

}  // namespace

double SensorParameters::step_angle_rad(std::uint32_t step) const {
  return resolution == 0 ? 0.0
                         : (static_cast<double>(step) - static_cast<double>(front_step)) * 2.0 *
                               std::numbers::pi / static_cast<double>(resolution);
}

bool parse_info_line(std::string_view line, std::string_view& key, std::string_view& value) {
  const std::size_t colon = line.find(':');
  if (line.size() < 4 || colon == std::string_view::npos || line[line.size() - 2] != ';') {
    return false;
  }
  const std::string_view summed = line.substr(0, line.size() - 2);
  if (checksum_of(summed) != line.back()) return false;
  key = summed.substr(0, colon);
  value = summed.substr(colon + 1);
  return true;
}

hal::Status parse_version(const ScipReply& reply, SensorVersion& out) {
  return each_info_line(reply, "VV", [&](std::string_view key, std::string_view value) {
    if (key == "VEND") out.vendor.assign(value);
    if (key == "PROD") out.product.assign(value);
    if (key == "FIRM") out.firmware.assign(value);
    if (key == "PROT") out.protocol.assign(value);
    if (key == "SERI") out.serial.assign(value);
  });
}

hal::Status parse_parameters(const ScipReply& reply, SensorParameters& out) {
  out = SensorParameters{};
  std::uint32_t seen = 0;
  bool numbers_ok = true;
  const char* bad_key = "";
  auto status = each_info_line(reply, "PP", [&](std::string_view key, std::string_view value) {
    struct Field {
      const char* key;
      std::uint32_t* target;
    };
    const Field fields[] = {{"DMIN", &out.min_range_mm}, {"DMAX", &out.max_range_mm},
                            {"ARES", &out.resolution},   {"AMIN", &out.first_step},
                            {"AMAX", &out.last_step},    {"AFRT", &out.front_step},
                            {"SCAN", &out.scan_rpm}};
    if (key == "MODL") out.model.assign(value);
    for (std::uint32_t f = 0; f < 7; ++f) {
      if (key != fields[f].key) continue;
      seen |= 1u << f;
      if (!decimal(value, *fields[f].target) && numbers_ok) {
        numbers_ok = false;
        bad_key = fields[f].key;
      }
    }
  });
  if (!status) return status;
  if (!numbers_ok) return Error::make(ErrorCode::kParseError, "PP: %s is not a number", bad_key);
  if (seen != 0x7F) {
    return Error::make(ErrorCode::kParseError,
                       "PP: missing one of DMIN, DMAX, ARES, AMIN, AMAX, AFRT, SCAN");
  }
  if (out.resolution == 0 || out.first_step > out.last_step || out.front_step < out.first_step ||
      out.front_step > out.last_step || out.min_range_mm >= out.max_range_mm ||
      out.last_step - out.first_step + 1 > hal::LidarScan::kMaxBeams) {
    return Error::make(ErrorCode::kParseError,
                       "PP: inconsistent parameters (ARES %u, AMIN %u, AMAX %u, AFRT %u, DMIN %u, "
                       "DMAX %u)",
                       out.resolution, out.first_step, out.last_step, out.front_step,
                       out.min_range_mm, out.max_range_mm);
  }
  return hal::Status::success();
}

hal::Status parse_state(const ScipReply& reply, SensorState& out) {
  return each_info_line(reply, "II", [&](std::string_view key, std::string_view value) {
    if (key == "MODL") out.model.assign(value);
    if (key == "LASR") out.laser.assign(value);
    if (key == "SCSP") out.motor_speed.assign(value);
    if (key == "MESM") out.measuring_mode.assign(value);
    if (key == "SBPS") out.bit_rate.assign(value);
    if (key == "TIME") out.time.assign(value);
    if (key == "STAT") out.status.assign(value);
  });
}

}  // namespace socnav::drivers::hokuyo
