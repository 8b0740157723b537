#include "socnav/planner/give_way.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "person_reports.hpp"

namespace socnav::planner {
namespace {

// A corridor along x, 2 m wide (y from 0 to 2), 10 m long, of 5 cm pixels, inflated by the
// base's radius; the base stands in its middle at (5, 1), heading along +x.
class GiveWayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    constexpr std::uint32_t kW = 200, kH = 40;
    std::vector<std::uint8_t> states(kW * kH, 0);
    for (std::uint32_t i = 0; i < kW; ++i) states[i] = states[(kH - 1) * kW + i] = 1;
    ASSERT_TRUE(map_->assign(kW, kH, 0.05, 0.0, 0.0, states));
    map_->inflate(0.215);
  }
  GiveWayStep step(std::span<const PersonReport> people, double speed_mps = 0.0) {
    return plan_give_way({5.0, 1.0, 0.0, speed_mps}, people, *map_, guard_, config_);
  }

  std::unique_ptr<ObstacleMap> map_ = std::make_unique<ObstacleMap>();
  WalkerGuardConfig guard_;
  GiveWayConfig config_;
};

TEST_F(GiveWayTest, AnUnawareWalkerHeadOnMakesTheBaseStepOffTheirLine) {
  // Coming down the corridor 0.1 m to the base's left at 0.8 m/s: they would walk into it.
  const std::array<PersonReport, 1> people{report(1, 7.5, 1.1, -0.8, 0.0, false)};
  const GiveWayStep s = step(people);
  ASSERT_TRUE(s.taken);
  EXPECT_LT(s.planned_gap_m, 0.2);
  EXPECT_GT(s.stepping_gap_m, s.planned_gap_m + config_.min_gain_m);
  // Off their line, to the base's right (away from the side they come down on), at its speed.
  EXPECT_LT(s.vy_mps, -0.1);
  EXPECT_NEAR(std::hypot(s.vx_mps, s.vy_mps), config_.speed_mps, 1e-9);
}

TEST_F(GiveWayTest, AnAwareWalkerOrOneWhoPassesClearChangesNothing) {
  const std::array<PersonReport, 1> aware{report(1, 7.5, 1.1, -0.8, 0.0, true)};
  EXPECT_FALSE(step(aware).taken);
  // Passing 0.8 m aside is beyond the clearance.
  const std::array<PersonReport, 1> clear{report(1, 7.5, 1.8, -0.8, 0.0, false)};
  EXPECT_FALSE(step(clear).taken);
  // Standing: the model and the protective field deal with people standing.
  const std::array<PersonReport, 1> standing{report(1, 5.5, 1.0, 0.0, 0.0, false)};
  EXPECT_FALSE(step(standing).taken);
}

TEST_F(GiveWayTest, TheStepKeepsOffTheWallsAndOthers) {
  // Against the corridor's lower wall, the way off the line is up, towards the other wall.
  const std::array<PersonReport, 1> low{report(1, 7.5, 0.5, -0.8, 0.0, false)};
  const GiveWayStep s = plan_give_way({5.0, 0.45, 0.0, 0.0}, low, *map_, guard_, config_);
  ASSERT_TRUE(s.taken);
  EXPECT_GT(s.vy_mps, 0.1);
  // Someone standing where that step would lead: the base steps aslant, and stops short of them.
  const std::array<PersonReport, 2> boxed{report(1, 7.5, 0.5, -0.8, 0.0, false),
                                          report(2, 5.0, 1.1, 0.0, 0.0, true)};
  const GiveWayStep t = plan_give_way({5.0, 0.45, 0.0, 0.0}, boxed, *map_, guard_, config_);
  ASSERT_TRUE(t.taken);
  EXPECT_GT(std::abs(t.vx_mps), 0.1);
  const double step_s = config_.max_step_m / config_.speed_mps;
  EXPECT_GT(std::hypot(5.0 + step_s * t.vx_mps - 5.0, 0.45 + step_s * t.vy_mps - 1.1),
            0.435);  // touching
  EXPECT_GT(t.stepping_gap_m, t.planned_gap_m);
}

TEST_F(GiveWayTest, OnACoarseGridTheWallsAreCheckedInMetres) {
  // The paper's maps: 0.75 m pixels, a wall along the bottom row (y below 0.75 m). A base 0.3 m
  // above it sits in a free pixel whose inflation cannot see the wall so near: a step that ends
  // in the same pixel may still put the base's edge into the wall.
  std::vector<std::uint8_t> states(12 * 4, 0);
  for (std::uint32_t i = 0; i < 12; ++i) states[i] = 1;
  auto grid = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(grid->assign(12, 4, 0.75, 0.0, 0.0, states));
  grid->inflate(0.215);
  const double step_s = config_.max_step_m / config_.speed_mps;
  int taken = 0;
  // Walkers onto the base's line from every side above the wall.
  for (int k = 0; k < 8; ++k) {
    const double a = std::numbers::pi * (k + 0.5) / 8.0;  // where they come from
    const std::array<PersonReport, 1> people{report(1, 4.5 + 2.0 * std::cos(a),
                                                    1.05 + 2.0 * std::sin(a), -0.8 * std::cos(a),
                                                    -0.8 * std::sin(a), false)};
    const GiveWayStep s = plan_give_way({4.5, 1.05, 0.0, 0.0}, people, *grid, guard_, config_);
    if (!s.taken) continue;
    ++taken;
    EXPECT_GT(1.05 + step_s * s.vy_mps - 0.75, 0.215) << "walker from " << a << " rad";
  }
  EXPECT_GT(taken, 4);
}

TEST_F(GiveWayTest, BesideAWallTheBaseTakesTheShorterStepTheWallLeaves) {
  // 0.7 m above the lower wall (its face at 0.05 m): the wall leaves 0.38 m down before the
  // base's clearance, not the whole step. A walker comes 0.3 m above the base's line: the way
  // off it is down, as far as the wall lets the base go.
  const std::array<PersonReport, 1> people{report(1, 7.5, 1.0, -0.8, 0.0, false)};
  const GiveWayStep s = plan_give_way({5.0, 0.7, 0.0, 0.0}, people, *map_, guard_, config_);
  ASSERT_TRUE(s.taken);
  EXPECT_LT(s.vy_mps, -0.1);
  EXPECT_GT(s.stepping_gap_m, s.planned_gap_m + config_.min_gain_m);
}

TEST_F(GiveWayTest, AStepUnderWayGoesOnWhileItIsNoWorseThanThePlan) {
  const std::array<PersonReport, 1> people{report(1, 7.5, 1.1, -0.8, 0.0, false)};
  const GiveWayStep first = step(people);
  ASSERT_TRUE(first.taken);
  // A gain no new step could make: only the step already under way is taken, and no other.
  config_.min_gain_m = 10.0;
  EXPECT_FALSE(step(people).taken);
  const GiveWayStep going_on =
      plan_give_way({5.0, 1.0, 0.0, 0.0}, people, *map_, guard_, config_, first.heading);
  ASSERT_TRUE(going_on.taken);
  EXPECT_EQ(going_on.heading, first.heading);
  EXPECT_DOUBLE_EQ(going_on.vx_mps, first.vx_mps);
  EXPECT_DOUBLE_EQ(going_on.vy_mps, first.vy_mps);
}

TEST_F(GiveWayTest, AGoThatLeavesTheBaseInTheWayIsReplacedToo) {
  // Going on along +x at 0.22 m/s into a walker on its line.
  const std::array<PersonReport, 1> people{report(1, 7.5, 1.0, -0.8, 0.0, false)};
  EXPECT_TRUE(step(people, 0.22).taken);
  config_.enabled = false;
  EXPECT_FALSE(step(people, 0.22).taken);
}

}  // namespace
}  // namespace socnav::planner
