#pragma once
// The payload of a GD/GE/MD/ME reply: a timestamp line, then the ranges (and, for GE/ME, the
// intensities) as 3-character values split into lines of at most 64 characters, each line with
// its own checksum. A value may straddle two lines, so the lines are checked, stripped of their
// checksums and joined before anything is decoded.
#include <array>
#include <cstdint>
#include <string_view>

#include "socnav/drivers/hokuyo/scip_reply.hpp"

namespace socnav::drivers::hokuyo {

// What a scan command asks for: steps start..end, `cluster` steps merged per value (0 counts as
// 1), with intensities (GE/ME) or without (GD/MD).
struct ScanRequest {
  std::uint16_t start_step = 0;
  std::uint16_t end_step = 1080;
  std::uint8_t cluster = 1;
  bool with_intensity = false;

  std::uint32_t value_count() const {
    const std::uint32_t c = cluster == 0 ? 1u : cluster;
    return end_step < start_step ? 0u : (end_step - start_step + c) / c;
  }
};

struct DecodedScan {
  static constexpr std::uint32_t kMaxValues = 1081;
  std::uint32_t timestamp_ms = 0;  // the sensor's 24-bit millisecond counter
  std::uint32_t count = 0;
  std::array<std::uint32_t, kMaxValues> range_mm{};
  std::array<std::uint32_t, kMaxValues> intensity{};
};

enum class ScanDecode : std::uint8_t {
  kOk,
  kNoTimestamp,   // missing or malformed timestamp line
  kChecksum,      // a line's checksum does not match (bad_line says which)
  kBadCharacter,  // a character outside the encoding
  kWrongLength,   // not the number of values the request asked for
};

const char* to_string(ScanDecode result);

// Decodes the payload lines of `reply` for `request` into `out`. `bad_line` is the index of the
// offending payload line where there is one.
ScanDecode decode_scan(const ScipReply& reply, const ScanRequest& request, DecodedScan& out,
                       std::uint32_t& bad_line);

// Parses the echo of a scan command ("MD" ssss eeee cc s nn, or "GD" ssss eeee cc), with or
// without its tag. False when it is not one.
struct ScanEcho {
  char command[2] = {};
  ScanRequest request;
  std::uint8_t skip = 0;
  std::uint8_t remaining = 0;  // MD/ME: scans still to come (0: continuous, or the last)
};
bool parse_scan_echo(std::string_view echo, ScanEcho& out);

}  // namespace socnav::drivers::hokuyo
