#include "socnav/drivers/net/ipv4.hpp"

#include <arpa/inet.h>

#include <charconv>
#include <cstring>

namespace socnav::drivers::net {

bool parse_ipv4(std::string_view text, std::uint32_t& address) {
  char buffer[INET_ADDRSTRLEN] = {};
  if (text.empty() || text.size() >= sizeof buffer) return false;
  std::memcpy(buffer, text.data(), text.size());
  in_addr parsed{};
  if (inet_pton(AF_INET, buffer, &parsed) != 1) return false;
  address = ntohl(parsed.s_addr);
  return true;
}

bool parse_ipv4_endpoint(std::string_view text, std::string_view& host, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) return false;
  const std::string_view digits = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() ||
      value > 65535) {
    return false;
  }
  std::uint32_t address = 0;
  if (!parse_ipv4(text.substr(0, colon), address)) return false;
  host = text.substr(0, colon);
  port = static_cast<std::uint16_t>(value);
  return true;
}

}  // namespace socnav::drivers::net
