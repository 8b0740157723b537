#include "socnav/drivers/net/ipv4.hpp"

#include <gtest/gtest.h>

namespace socnav::drivers::net {
namespace {

TEST(Ipv4, ReadsNumericAddressesOnly) {
  std::uint32_t a = 0;
  ASSERT_TRUE(parse_ipv4("192.168.0.10", a));
  EXPECT_EQ(a, 0xC0A8000Au);
  EXPECT_TRUE(is_loopback(0x7F000001u));
  EXPECT_FALSE(is_loopback(a));
  for (const char* bad : {"", "localhost", "192.168.0", "256.1.1.1", "1.2.3.4 "}) {
    EXPECT_FALSE(parse_ipv4(bad, a)) << bad;
  }
}

TEST(Ipv4, SplitsAnEndpointIntoHostAndPort) {
  std::string_view host;
  std::uint16_t port = 1;
  ASSERT_TRUE(parse_ipv4_endpoint("127.0.0.1:7460", host, port));
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 7460);
  ASSERT_TRUE(parse_ipv4_endpoint("127.0.0.1:0", host, port));  // any free port, to bind
  EXPECT_EQ(port, 0);
  for (const char* bad : {"127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:-1",
                          "127.0.0.1:+5", "127.0.0.1:7x", "robot:7460", ":7460"}) {
    EXPECT_FALSE(parse_ipv4_endpoint(bad, host, port)) << bad;
  }
}

}  // namespace
}  // namespace socnav::drivers::net
