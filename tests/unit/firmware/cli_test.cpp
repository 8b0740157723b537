#include "cli.hpp"

#include <gtest/gtest.h>

#include <array>

namespace socnav::app {
namespace {

constexpr CliOption kOptions[] = {
    {"count", "N", "a whole number"},
    {"angle", "DEG", "a decimal number"},
    {"quiet", nullptr, "a switch"},
};

// Parses `args` (after the program's name) against kOptions.
template <std::size_t N>
bool parse(Cli& cli, std::array<const char*, N> args) {
  std::array<char*, N + 1> argv{};
  argv[0] = const_cast<char*>("prog");
  for (std::size_t i = 0; i < N; ++i) argv[i + 1] = const_cast<char*>(args[i]);
  return cli.parse(static_cast<int>(N + 1), argv.data());
}

TEST(Cli, ReadsNumbersWithinTheirRangeAndFallsBackWhenAbsent) {
  Cli cli("prog", "test", kOptions);
  ASSERT_TRUE(parse(cli, std::array{"--count", "12", "--angle", "-80.5"}));
  std::uint64_t count = 0;
  double angle = 0.0, absent = 0.0;
  EXPECT_TRUE(cli.number("count", 3, 0, 100, count));
  EXPECT_EQ(count, 12u);
  EXPECT_TRUE(cli.real("angle", 0.0, -180.0, 180.0, angle));
  EXPECT_DOUBLE_EQ(angle, -80.5);
  Cli none("prog", "test", kOptions);
  ASSERT_TRUE(parse(none, std::array{"--quiet"}));
  EXPECT_TRUE(none.real("angle", 12.0, -180.0, 180.0, absent));
  EXPECT_DOUBLE_EQ(absent, 12.0);
  EXPECT_TRUE(none.has("quiet"));
}

TEST(Cli, RefusesMalformedAndOutOfRangeNumbers) {
  for (const char* bad : {"abc", "0.5x", "", "200", "nan"}) {
    Cli cli("prog", "test", kOptions);
    ASSERT_TRUE(parse(cli, std::array{"--angle", bad}));
    double angle = 7.0;
    EXPECT_FALSE(cli.real("angle", 0.0, -180.0, 180.0, angle)) << bad;
  }
  for (const char* bad : {"-1", "101", "1.5", "12a"}) {
    Cli cli("prog", "test", kOptions);
    ASSERT_TRUE(parse(cli, std::array{"--count", bad}));
    std::uint64_t count = 0;
    EXPECT_FALSE(cli.number("count", 3, 0, 100, count)) << bad;
  }
}

}  // namespace
}  // namespace socnav::app
