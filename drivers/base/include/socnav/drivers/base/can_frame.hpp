#pragma once
// One classic CAN frame, laid out byte for byte as Linux's `struct can_frame` (16 bytes: the
// identifier with its flag bits, the data length, three bytes the kernel reserves, then eight
// data bytes), so that the same bytes cross a SocketCAN socket and the socketpair that stands in
// for one where the kernel has no AF_CAN.
#include <array>
#include <cstdint>

namespace socnav::drivers::base {

struct CanFrame {
  std::uint32_t id = 0;  // the 11-bit identifier (COB-ID), or'ed with the flags below
  std::uint8_t dlc = 0;  // data bytes used, 0..8
  std::uint8_t pad = 0, reserved = 0, len8_dlc = 0;
  std::array<std::uint8_t, 8> data{};
};
static_assert(sizeof(CanFrame) == 16, "a CAN frame is Linux's 16-byte struct can_frame");

inline constexpr std::uint32_t kCanExtendedFlag = 0x80000000u;
inline constexpr std::uint32_t kCanRemoteFlag = 0x40000000u;
inline constexpr std::uint32_t kCanErrorFlag = 0x20000000u;  // an error frame from the controller
inline constexpr std::uint32_t kCanStandardMask = 0x7FFu;

}  // namespace socnav::drivers::base
