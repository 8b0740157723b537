#pragma once
// SCIP 2.0's character encoding and line checksum (Hokuyo, "Communication Protocol Specification
// SCIP 2.0"): every character carries 6 bits (its code minus 0x30), most significant first, so
// 2 characters hold 12 bits, 3 hold 18 (ranges in mm) and 4 hold 24 (timestamps in ms). A line's
// checksum character is the sum of its bytes, masked to 6 bits, plus 0x30.
#include <cstdint>
#include <string_view>

namespace socnav::drivers::hokuyo {

inline constexpr char kEncodingBase = 0x30;

// Decodes 1 to 4 characters; false when a character is outside the encoding's range.
constexpr bool decode_value(std::string_view chars, std::uint32_t& value) {
  if (chars.empty() || chars.size() > 4) return false;
  std::uint32_t v = 0;
  for (char c : chars) {
    const int bits = static_cast<unsigned char>(c) - kEncodingBase;
    if (bits < 0 || bits > 0x3F) return false;
    v = (v << 6) | static_cast<std::uint32_t>(bits);
  }
  value = v;
  return true;
}

// Writes `value` as `width` characters (its low 6 * width bits) to `out`.
constexpr void encode_value(std::uint32_t value, int width, char* out) {
  for (int i = width - 1; i >= 0; --i) {
    out[i] = static_cast<char>(kEncodingBase + (value & 0x3F));
    value >>= 6;
  }
}

constexpr char checksum_of(std::string_view bytes) {
  unsigned sum = 0;
  for (char c : bytes) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + kEncodingBase);
}

// A line as received (without its LF): the payload, then the checksum character.
constexpr bool line_checksum_ok(std::string_view line) {
  return line.size() >= 2 && checksum_of(line.substr(0, line.size() - 1)) == line.back();
}

}  // namespace socnav::drivers::hokuyo
