#include "socnav/drivers/base/twin_caster.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace socnav::drivers::base {
namespace {

const TwinCasterGeometry kHsr{};

TEST(TwinCaster, StraightAheadTurnsBothWheelsAlikeAndNotTheRoll) {
  const JointRates q = joint_rates(kHsr, {0.2, 0.0, 0.0}, 0.0);
  EXPECT_NEAR(q.right_radps, 0.2 / 0.0445, 1e-12);
  EXPECT_NEAR(q.left_radps, 0.2 / 0.0445, 1e-12);
  EXPECT_NEAR(q.roll_radps, 0.0, 1e-12);
}

TEST(TwinCaster, SidewaysWithTheCastersAheadSwingsThem) {
  // 0.1 m/s to the left with the casters along x: the caster assembly turns at 0.1 / s, the
  // wheels in opposite senses, and the roll joint takes the turn so that the body does not.
  const JointRates q = joint_rates(kHsr, {0.0, 0.1, 0.0}, 0.0);
  const double caster_rate = 0.1 / 0.110;
  EXPECT_NEAR(q.right_radps, caster_rate * 0.266 / (2 * 0.0445), 1e-12);
  EXPECT_NEAR(q.left_radps, -q.right_radps, 1e-12);
  EXPECT_NEAR(q.roll_radps, caster_rate, 1e-12);
  // With the casters turned to +90 degrees the same twist is plain rolling.
  const JointRates turned = joint_rates(kHsr, {0.0, 0.1, 0.0}, std::numbers::pi / 2);
  EXPECT_NEAR(turned.right_radps, 0.1 / 0.0445, 1e-12);
  EXPECT_NEAR(turned.left_radps, 0.1 / 0.0445, 1e-12);
  EXPECT_NEAR(turned.roll_radps, 0.0, 1e-12);
}

TEST(TwinCaster, TwistToJointsToTwistRoundTrips) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> v(-0.5, 0.5), w(-2.0, 2.0), phi(-4.0, 4.0);
  double worst = 0.0;
  for (int k = 0; k < 10'000; ++k) {
    const BodyTwist t{v(rng), v(rng), w(rng)};
    const double a = phi(rng);
    const BodyTwist back = body_twist(kHsr, joint_rates(kHsr, t, a), a);
    worst = std::max({worst, std::abs(back.vx_mps - t.vx_mps), std::abs(back.vy_mps - t.vy_mps),
                      std::abs(back.omega_radps - t.omega_radps)});
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(TwinCaster, SaturationKeepsTheTwistsDirectionWithinTheLimits) {
  const BodyTwist fast{1.5, -0.8, 1.0};
  const double a = 0.4;
  const BodyTwist s = saturate(kHsr, fast, a);
  const JointRates q = joint_rates(kHsr, s, a);
  const double worst = std::max({std::abs(q.right_radps) / kHsr.wheel_limit_radps,
                                 std::abs(q.left_radps) / kHsr.wheel_limit_radps,
                                 std::abs(q.roll_radps) / kHsr.roll_limit_radps});
  EXPECT_NEAR(worst, 1.0, 1e-12);  // at the limit, not beyond
  const double scale = s.vx_mps / fast.vx_mps;
  EXPECT_LT(scale, 1.0);
  EXPECT_NEAR(s.vy_mps, fast.vy_mps * scale, 1e-12);
  EXPECT_NEAR(s.omega_radps, fast.omega_radps * scale, 1e-12);
  const BodyTwist slow{0.1, 0.0, 0.1};  // within the limits: unchanged
  const BodyTwist same = saturate(kHsr, slow, a);
  EXPECT_EQ(same.vx_mps, slow.vx_mps);
  EXPECT_EQ(same.omega_radps, slow.omega_radps);
}

}  // namespace
}  // namespace socnav::drivers::base
