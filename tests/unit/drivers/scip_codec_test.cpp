#include "socnav/drivers/hokuyo/scip_codec.hpp"

#include <gtest/gtest.h>

#include <string>

namespace socnav::drivers::hokuyo {
namespace {

std::string encoded(std::uint32_t value, int width) {
  std::string out(static_cast<std::size_t>(width), '?');
  encode_value(value, width, out.data());
  return out;
}

// The examples of the SCIP 2.0 specification.
TEST(ScipCodec, DecodesTheSpecificationsExamples) {
  std::uint32_t v = 0;
  ASSERT_TRUE(decode_value("1Dh", v));
  EXPECT_EQ(v, 5432u);
  ASSERT_TRUE(decode_value("m2@0", v));
  EXPECT_EQ(v, 16'000'000u);
  ASSERT_TRUE(decode_value("0", v));
  EXPECT_EQ(v, 0u);
  ASSERT_TRUE(decode_value("oo", v));  // the largest 2-character value
  EXPECT_EQ(v, 4095u);
  EXPECT_EQ(encoded(5432, 3), "1Dh");
  EXPECT_EQ(encoded(16'000'000, 4), "m2@0");
}

TEST(ScipCodec, RoundTripsEveryWidth) {
  for (int width = 2; width <= 4; ++width) {
    const std::uint32_t max = (1u << (6 * width)) - 1;
    for (std::uint32_t value : {0u, 1u, 63u, 64u, 1000u, max / 3, max}) {
      std::uint32_t back = 0;
      ASSERT_TRUE(decode_value(encoded(value & max, width), back));
      EXPECT_EQ(back, value & max);
    }
  }
}

TEST(ScipCodec, RejectsCharactersOutsideTheEncoding) {
  std::uint32_t v = 7;
  EXPECT_FALSE(decode_value("1D/", v));  // 0x2F is below 0x30
  EXPECT_FALSE(decode_value("p00", v));  // 0x70 is above 0x6F
  EXPECT_FALSE(decode_value("", v));
  EXPECT_FALSE(decode_value("00000", v));
  EXPECT_EQ(v, 7u);  // untouched on failure
}

// Hand-computed: "00" sums to 0x60, & 0x3F = 0x20, + 0x30 = 'P'; "99" to 0x72 -> 'b';
// 1000 ms is "00?X" (0, 0, 15, 40), summing to 247 -> 55 -> 'g'; 254 mm is "03n" -> 209 -> 'A'.
TEST(ScipCodec, ComputesLineChecksums) {
  EXPECT_EQ(checksum_of("00"), 'P');
  EXPECT_EQ(checksum_of("99"), 'b');
  EXPECT_EQ(encoded(1000, 4), "00?X");
  EXPECT_TRUE(line_checksum_ok("00?Xg"));
  EXPECT_EQ(encoded(254, 3), "03n");
  EXPECT_TRUE(line_checksum_ok("03nA"));
  EXPECT_FALSE(line_checksum_ok("03nB"));
  EXPECT_FALSE(line_checksum_ok("A"));
  // Parameter lines sum KEY:VALUE without the ';' (the specification's DMIN:20;4).
  EXPECT_EQ(checksum_of("DMIN:20"), '4');
}

}  // namespace
}  // namespace socnav::drivers::hokuyo
