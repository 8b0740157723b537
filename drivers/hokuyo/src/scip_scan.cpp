#include "socnav/drivers/hokuyo/scip_scan.hpp"

#include "socnav/drivers/hokuyo/scip_codec.hpp"

namespace socnav::drivers::hokuyo {
namespace {

bool decimal(std::string_view digits, std::uint32_t& value) {
  if (digits.empty()) return false;
  std::uint32_t v = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::uint32_t>(c - '0');
  }
  value = v;
  return true;
}

}  // namespace

const char* to_string(ScanDecode result) {
  switch (result) {
    case ScanDecode::kOk:
      return "ok";
    case ScanDecode::kNoTimestamp:
      return "malformed timestamp line";
    case ScanDecode::kChecksum:
      return "checksum mismatch";
    case ScanDecode::kBadCharacter:
      return "character outside the encoding";
    case ScanDecode::kWrongLength:
      return "wrong number of values";
  }
  return "?";
}

ScanDecode decode_scan(const ScipReply& reply, const ScanRequest& request, DecodedScan& out,
                       std::uint32_t& bad_line) {
  bad_line = 0;
  out.count = 0;
  if (reply.line_count == 0 || reply.lines[0].size() != 5) return ScanDecode::kNoTimestamp;
  if (!line_checksum_ok(reply.lines[0])) return ScanDecode::kChecksum;
  if (!decode_value(reply.lines[0].substr(0, 4), out.timestamp_ms))
    return ScanDecode::kBadCharacter;

  const std::uint32_t width = request.with_intensity ? 6 : 3;
  const std::uint32_t expected = request.value_count();
  if (expected > DecodedScan::kMaxValues) return ScanDecode::kWrongLength;
  // Joined data without the checksums: at most 1081 values of 6 characters.
  std::array<char, DecodedScan::kMaxValues * 6> joined{};
  std::uint32_t length = 0;
  for (std::uint32_t i = 1; i < reply.line_count; ++i) {
    const std::string_view line = reply.lines[i];
    if (line.size() < 2 || line.size() > 65) {
      bad_line = i;
      return ScanDecode::kWrongLength;
    }
    if (!line_checksum_ok(line)) {
      bad_line = i;
      return ScanDecode::kChecksum;
    }
    const std::size_t data = line.size() - 1;
    if (length + data > joined.size()) return ScanDecode::kWrongLength;
    for (std::size_t k = 0; k < data; ++k) joined[length++] = line[k];
  }
  if (length != expected * width) return ScanDecode::kWrongLength;
  const std::string_view all(joined.data(), length);
  for (std::uint32_t v = 0; v < expected; ++v) {
    if (!decode_value(all.substr(v * width, 3), out.range_mm[v])) return ScanDecode::kBadCharacter;
    out.intensity[v] = 0;
    if (request.with_intensity && !decode_value(all.substr(v * width + 3, 3), out.intensity[v])) {
      return ScanDecode::kBadCharacter;
    }
  }
  out.count = expected;
  return ScanDecode::kOk;
}

bool parse_scan_echo(std::string_view echo, ScanEcho& out) {
  echo = echo.substr(0, echo.find(';'));
  out = ScanEcho{};
  if (echo.size() < 12) return false;
  const std::string_view cmd = echo.substr(0, 2);
  const bool streaming = cmd == "MD" || cmd == "ME";
  if (!streaming && cmd != "GD" && cmd != "GE") return false;
  if (echo.size() != (streaming ? 15u : 12u)) return false;
  std::uint32_t start = 0, end = 0, cluster = 0;
  if (!decimal(echo.substr(2, 4), start) || !decimal(echo.substr(6, 4), end) ||
      !decimal(echo.substr(10, 2), cluster)) {
    return false;
  }
  out.command[0] = cmd[0];
  out.command[1] = cmd[1];
  out.request.start_step = static_cast<std::uint16_t>(start);
  out.request.end_step = static_cast<std::uint16_t>(end);
  out.request.cluster = static_cast<std::uint8_t>(cluster);
  out.request.with_intensity = cmd[1] == 'E';
  if (streaming) {
    std::uint32_t skip = 0, remaining = 0;
    if (!decimal(echo.substr(12, 1), skip) || !decimal(echo.substr(13, 2), remaining)) return false;
    out.skip = static_cast<std::uint8_t>(skip);
    out.remaining = static_cast<std::uint8_t>(remaining);
  }
  return true;
}

}  // namespace socnav::drivers::hokuyo
