#include "socnav/drivers/net/ipv4.hpp"

#include <arpa/inet.h>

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

}  // namespace socnav::drivers::net
