#include "socnav/hal/sim/sim_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string_view>

namespace socnav::hal::sim {
namespace {

constexpr std::string_view kRoom[] = {
    "#####",
    "#...#",
    "#...#",
    "#####",
};

class SimMapTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(map_.assign_ascii(kRoom, 1.0, 0.0, 0.0)); }
  SimMap map_;
};

TEST_F(SimMapTest, StoresTheTopRowAtTheTop) {
  EXPECT_TRUE(map_.cell_occupied(0, 0));
  EXPECT_FALSE(map_.cell_occupied(1, 1));
  EXPECT_TRUE(map_.cell_occupied(2, 3));
  EXPECT_FALSE(map_.cell_occupied(9, 9));  // outside: free
  EXPECT_FALSE(map_.occupied_at(2.5, 2.5));
  EXPECT_TRUE(map_.occupied_at(4.5, 2.5));
}

TEST_F(SimMapTest, RaysStopAtTheFirstWall) {
  EXPECT_NEAR(map_.cast_ray(2.5, 2.0, 0.0, 10.0), 1.5, 1e-12);               // east wall at x = 4
  EXPECT_NEAR(map_.cast_ray(2.5, 2.0, std::numbers::pi, 10.0), 1.5, 1e-12);  // west wall at x = 1
  EXPECT_NEAR(map_.cast_ray(2.5, 2.0, std::numbers::pi / 2, 10.0), 1.0,
              1e-12);  // top wall at y = 3
  // Diagonal to the corner region: hits x = 4 or y = 3, whichever first.
  EXPECT_NEAR(map_.cast_ray(2.0, 2.0, std::numbers::pi / 4, 10.0), std::sqrt(2.0), 1e-9);
  EXPECT_LT(map_.cast_ray(2.5, 2.0, 0.0, 1.0), 0.0);  // out of range
}

TEST_F(SimMapTest, RaysFromOutsideEnterTheGrid) {
  EXPECT_NEAR(map_.cast_ray(-3.0, 2.5, 0.0, 10.0), 3.0, 1e-12);
  EXPECT_LT(map_.cast_ray(-3.0, 2.5, std::numbers::pi, 10.0), 0.0);  // pointing away
}

TEST_F(SimMapTest, DiscCollisionUsesTheCellEdges) {
  EXPECT_FALSE(map_.disc_collides(2.5, 2.0, 0.4));
  EXPECT_TRUE(map_.disc_collides(3.7, 2.0, 0.4));  // reaches x = 4
}

TEST(SimMap, RejectsBadInput) {
  SimMap map;
  constexpr std::string_view kRagged[] = {"...", ".."};
  EXPECT_FALSE(map.assign_ascii(kRagged, 1.0, 0, 0));
  constexpr std::string_view kStrange[] = {"..x"};
  EXPECT_FALSE(map.assign_ascii(kStrange, 1.0, 0, 0));
  constexpr std::string_view kFine[] = {"..."};
  EXPECT_FALSE(map.assign_ascii(kFine, 0.0, 0, 0));
  EXPECT_FALSE(map.assign(2000, 2000, 0.05, 0, 0, {}));
}

}  // namespace
}  // namespace socnav::hal::sim
