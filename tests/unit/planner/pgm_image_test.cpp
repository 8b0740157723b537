#include "socnav/planner/pgm_image.hpp"

#include <gtest/gtest.h>

#include <string>

namespace socnav::planner {
namespace {

TEST(PgmImage, DecodesBinaryWithComments) {
  const std::string bytes =
      std::string("P5\n# made by hand\n3 2\n255\n") + std::string("\x00\x7f\xff\x01\x02\xcd", 6);
  GreyImage img;
  ASSERT_TRUE(decode_pgm(bytes, "a.pgm", 100, img));
  EXPECT_EQ(img.width, 3u);
  EXPECT_EQ(img.height, 2u);
  EXPECT_EQ(img.pixels[0], 0);
  EXPECT_EQ(img.pixels[2], 255);
  EXPECT_EQ(img.pixels[5], 205);
}

TEST(PgmImage, DecodesPlainAndSixteenBit) {
  GreyImage img;
  ASSERT_TRUE(decode_pgm("P2 2 2 15\n0 15\n7 3\n", "b.pgm", 100, img));
  EXPECT_EQ(img.max_value, 15u);
  EXPECT_EQ(img.pixels[1], 15);
  EXPECT_EQ(img.pixels[2], 7);
  const std::string wide = std::string("P5 2 1 65535\n") + "\x01\x02\xff\xff";
  ASSERT_TRUE(decode_pgm(wide, "c.pgm", 100, img));
  EXPECT_EQ(img.pixels[0], 0x0102);
  EXPECT_EQ(img.pixels[1], 0xffff);
}

TEST(PgmImage, RejectsBrokenFiles) {
  GreyImage img;
  EXPECT_FALSE(decode_pgm("P6 1 1 255\n\x01\x02\x03", "rgb.ppm", 100, img));
  EXPECT_FALSE(decode_pgm("P5 4 4 255\n\x01\x02", "short.pgm", 100, img));
  EXPECT_FALSE(decode_pgm("P5 4 x 255\n", "header.pgm", 100, img));
  EXPECT_FALSE(decode_pgm("P2 2 1 10\n3 11\n", "above.pgm", 100, img));
  EXPECT_FALSE(decode_pgm("P5 0 4 255\n", "empty.pgm", 100, img));
  const hal::Status big = decode_pgm("P5 100 100 255\n", "big.pgm", 100, img);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.view().find("downsample"), std::string_view::npos);
  const hal::Status png = decode_pgm("\x89PNG\r\n\x1a\n....", "map.png", 100, img);
  ASSERT_FALSE(png);
  EXPECT_NE(png.error().message.view().find("PNG"), std::string_view::npos);
}

}  // namespace
}  // namespace socnav::planner
