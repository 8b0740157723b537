#include "socnav/planner/walker_guard.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "person_reports.hpp"

namespace socnav::planner {
namespace {

// The base at the origin heading along +x at the HSR's 0.22 m/s.
constexpr BaseMotion kBase{0.0, 0.0, 0.0, 0.22};

PersonReport walker(double x, double y, double vx, double vy, bool aware = false) {
  return report(1, x, y, vx, vy, aware);
}

bool holds(const PersonReport& p, const BaseMotion& base = kBase,
           const WalkerGuardConfig& config = {}) {
  const std::array<PersonReport, 1> people{p};
  return walker_guard_holds(base, people, config);
}

TEST(WalkerGuard, HoldsTheBaseOutOfAnUnawareWalkersWay) {
  // They cross the base's line 0.7 m ahead in 2.8 s, when the base going on would be there too;
  // standing lets them pass 0.7 m off.
  EXPECT_TRUE(holds(walker(0.7, 1.4, 0.0, -0.5)));
}

TEST(WalkerGuard, HoldsWhenStandingIsNearerThanGoingOn) {
  // Coming down on a slant that meets the base's way 0.2 m ahead of where it stands: too near
  // either way, but going on walks into them.
  EXPECT_TRUE(holds(walker(1.5, 0.5, -0.5, -0.25)));
}

TEST(WalkerGuard, AnAwareWalkerStopsShortAndIsLeftToTheModel) {
  EXPECT_FALSE(holds(walker(1.5, 0.5, -0.5, -0.25, true)));
}

TEST(WalkerGuard, APersonStandingIsLeftToTheModelAndTheProtectiveField) {
  EXPECT_FALSE(holds(walker(0.6, 0.0, 0.1, 0.0)));
}

TEST(WalkerGuard, HeadOnTheBaseStandsRatherThanDriveIntoThem) {
  // Standing does not keep them off (waiting leads to Avoid), but the base does not close in.
  EXPECT_TRUE(holds(walker(2.0, 0.0, -0.6, 0.0)));
  // Overtaking it on its line from behind, they would reach a base standing sooner.
  EXPECT_FALSE(holds(walker(-1.5, 0.0, 0.6, 0.0)));
}

TEST(WalkerGuard, WalkersFarOffOrGoingAwayDoNotHold) {
  EXPECT_FALSE(holds(walker(1.5, 3.0, -0.5, 0.0)));   // passes 3 m to the side
  EXPECT_FALSE(holds(walker(-0.5, 0.6, -0.6, 0.0)));  // behind, walking away
  EXPECT_FALSE(holds(walker(6.0, 0.5, -0.5, -0.1)));  // beyond the horizon
}

TEST(WalkerGuard, FollowsTheBasesHeadingAndSpeed) {
  // The same slanting walker, seen from a base heading along +y: its way no longer crosses theirs.
  const BaseMotion north{0.0, 0.0, std::numbers::pi / 2.0, 0.22};
  EXPECT_FALSE(holds(walker(1.5, 0.5, -0.5, -0.25), north));
  // A base that is not going on has nothing to hold.
  EXPECT_FALSE(holds(walker(1.5, 0.5, -0.5, -0.25), {0.0, 0.0, 0.0, 0.0}));
}

TEST(WalkerGuard, OffHoldsNothing) {
  WalkerGuardConfig off;
  off.enabled = false;
  EXPECT_FALSE(holds(walker(1.5, 0.5, -0.5, -0.25), kBase, off));
}

TEST(WalkerGuard, TheNearestWalkerWhoseWayItCrossesIsEnough) {
  const std::array<PersonReport, 2> people{walker(1.5, 3.0, -0.5, 0.0),
                                           walker(1.5, 0.5, -0.5, -0.25)};
  EXPECT_TRUE(walker_guard_holds(kBase, people, {}));
}

}  // namespace
}  // namespace socnav::planner
