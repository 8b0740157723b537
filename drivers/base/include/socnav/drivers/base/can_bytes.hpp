#pragma once
// Little-endian values in a CAN frame's data, as CANopen puts every multi-byte value on the bus.
// `at` + the value's size must not pass the eight data bytes; callers check the frame's dlc.
#include <cstdint>

#include "socnav/drivers/base/can_frame.hpp"

namespace socnav::drivers::base {

inline void put_u16(CanFrame& f, int at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

inline void put_u32(CanFrame& f, int at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) f.data[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

inline std::uint16_t get_u16(const CanFrame& f, int at) {
  return static_cast<std::uint16_t>(f.data[at] | f.data[at + 1] << 8);
}

inline std::uint32_t get_u32(const CanFrame& f, int at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(f.data[at + k]) << (8 * k);
  return v;
}

}  // namespace socnav::drivers::base
