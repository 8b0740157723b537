#pragma once
// IPv4 addresses as the drivers take them: numeric text ("192.168.0.10"), no name lookup (a
// lookup may block, and a robot's devices have fixed addresses).
#include <cstdint>
#include <string_view>

namespace socnav::drivers::net {

// "A.B.C.D" to an address in host byte order; false when the text is not one.
bool parse_ipv4(std::string_view text, std::uint32_t& address);
// "A.B.C.D:PORT": the host's text (a numeric IPv4 address) and the port (0 to 65535); false when
// the text is not that.
bool parse_ipv4_endpoint(std::string_view text, std::string_view& host, std::uint16_t& port);
// 127.0.0.0/8: reachable from this machine only.
constexpr bool is_loopback(std::uint32_t address) {
  return (address >> 24) == 127;
}

}  // namespace socnav::drivers::net
