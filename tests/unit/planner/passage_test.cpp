#include "socnav/planner/passage.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

namespace socnav::planner {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

// A hall 6 m by 4 m of 5 cm pixels, split across x = 3 m by a wall 0.3 m thick with a door 1.2 m
// wide (y from 1.4 to 2.6).
class PassageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    constexpr std::uint32_t kW = 120, kH = 80;
    std::vector<std::uint8_t> states(kW * kH, 0);
    for (std::uint32_t j = 0; j < kH; ++j) {
      if (j >= 28 && j < 52) continue;  // the door
      for (std::uint32_t i = 60; i < 66; ++i) states[j * kW + i] = 1;
    }
    ASSERT_TRUE(map_->assign(kW, kH, 0.05, 0.0, 0.0, states));
  }
  std::unique_ptr<ObstacleMap> map_ = std::make_unique<ObstacleMap>();
};

TEST_F(PassageTest, TheWidthAcrossADoorIsTheDoors) {
  EXPECT_NEAR(free_width_across(*map_, 3.15, 2.0, 0.0, 5.0), 1.2, 0.1);
  // In the hall the width across runs to the map's edges (4 m), or stops at what is asked.
  EXPECT_NEAR(free_width_across(*map_, 1.5, 2.0, 0.0, 5.0), 4.0, 0.1);
  EXPECT_NEAR(free_width_across(*map_, 1.5, 2.0, 0.0, 2.5), 2.5, 0.06);
  // Along the wall, looking across x, it is the hall's width each side of it less the wall.
  EXPECT_NEAR(free_width_across(*map_, 2.0, 1.0, kHalfPi, 6.0), 3.0, 0.1);
}

TEST_F(PassageTest, ABaseInOrNearTheDoorIsInAPassage) {
  EXPECT_TRUE(in_passage(*map_, 3.15, 2.0, 0.0, 1.5, 0.5));
  EXPECT_TRUE(in_passage(*map_, 2.7, 2.0, 0.0, 1.5, 0.5));  // half a metre before it
  EXPECT_TRUE(in_passage(*map_, 3.6, 2.0, std::numbers::pi, 1.5, 0.5));
  EXPECT_FALSE(in_passage(*map_, 2.0, 2.0, 0.0, 1.5, 0.5));  // a metre before it
  EXPECT_FALSE(in_passage(*map_, 4.5, 2.0, 0.0, 1.5, 0.5));
  // A door wider than the width asked for is no passage.
  EXPECT_FALSE(in_passage(*map_, 3.15, 2.0, 0.0, 1.0, 0.5));
}

}  // namespace
}  // namespace socnav::planner
