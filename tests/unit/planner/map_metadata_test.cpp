#include "socnav/planner/map_metadata.hpp"

#include <gtest/gtest.h>

#include <string>

namespace socnav::planner {
namespace {

constexpr const char* kGood =
    "image: testmap.pgm\n"
    "resolution: 0.050000\n"
    "origin: [-10.000000, -10.000000, 0.000000]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.196  # a comment\n"
    "mode: trinary\n";

std::string error_of(const std::string& text) {
  auto r = parse_map_metadata(text, "m.yaml");
  EXPECT_FALSE(r) << text;
  return r ? std::string() : std::string(r.error().message.view());
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(MapMetadata, ReadsMapServerYaml) {
  auto r = parse_map_metadata(kGood, "m.yaml");
  ASSERT_TRUE(r) << r.error().message.c_str();
  EXPECT_EQ(r.value().image, "testmap.pgm");
  EXPECT_DOUBLE_EQ(r.value().resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(r.value().origin_x_m, -10.0);
  EXPECT_FALSE(r.value().negate);
  EXPECT_DOUBLE_EQ(r.value().free_thresh, 0.196);
  EXPECT_EQ(r.value().mode, MapMode::kTrinary);
  auto quoted = parse_map_metadata(replace(kGood, "testmap.pgm", "\"my map.pgm\""), "m.yaml");
  ASSERT_TRUE(quoted);
  EXPECT_EQ(quoted.value().image, "my map.pgm");
}

TEST(MapMetadata, RejectsEachMalformedFieldByName) {
  const std::string text = kGood;
  EXPECT_NE(error_of(replace(text, "0.050000", "-1")).find("m.yaml:2: resolution"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "0.050000", "fine")).find("resolution"), std::string::npos);
  EXPECT_NE(error_of(replace(text, "[-10.000000, -10.000000, 0.000000]", "[1, 2]")).find("origin"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "[-10.000000, -10.000000, 0.000000]", "1 2 3")).find("origin"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "negate: 0", "negate: 2")).find("negate"), std::string::npos);
  EXPECT_NE(error_of(replace(text, "0.65", "1.5")).find("occupied_thresh"), std::string::npos);
  EXPECT_NE(error_of(replace(text, "0.196", "0.9")).find("below occupied_thresh"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "trinary", "fancy")).find("mode"), std::string::npos);
  EXPECT_NE(error_of(replace(text, "image: testmap.pgm\n", "")).find("'image' is missing"),
            std::string::npos);
  EXPECT_NE(error_of(text + "resolutoin: 1\n").find("unknown key 'resolutoin'"), std::string::npos);
  EXPECT_NE(error_of(text + "negate: 1\n").find("twice"), std::string::npos);
  EXPECT_NE(error_of(text + "just words\n").find("expected 'key: value'"), std::string::npos);
}

}  // namespace
}  // namespace socnav::planner
