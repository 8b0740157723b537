#pragma once
// IPv4 addresses as the drivers take them: numeric text ("192.168.0.10"), no name lookup (a
// lookup may block, and a robot's devices have fixed addresses).
#include <cstdint>
#include <string_view>

namespace socnav::drivers::net {

// "A.B.C.D" to an address in host byte order; false when the text is not one.
bool parse_ipv4(std::string_view text, std::uint32_t& address);
// 127.0.0.0/8: reachable from this machine only.
constexpr bool is_loopback(std::uint32_t address) {
  return (address >> 24) == 127;
}

}  // namespace socnav::drivers::net
