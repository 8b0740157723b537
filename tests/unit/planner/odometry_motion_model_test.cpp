#include "socnav/planner/odometry_motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace socnav::planner {
namespace {

TEST(OdometryMotionModel, AStepIsATurnALineAndATurnThatLeadBackToTheSecondPose) {
  const PlanarPose from{1.0, 2.0, 0.5}, to{1.8, 2.9, -0.4};
  const OdometryStep step = OdometryStep::between(from, to);
  EXPECT_NEAR(step.trans_m, std::hypot(0.8, 0.9), 1e-12);
  hal::Random random(1);
  const PlanarPose back = sample_motion(from, step, StepVariances{}, random);
  EXPECT_NEAR(back.x_m, to.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, to.y_m, 1e-12);
  EXPECT_NEAR(back.yaw_rad, to.yaw_rad, 1e-12);
}

TEST(OdometryMotionModel, AReverseAddsTheNoiseOfASmallTurnNotOfAHalfTurn) {
  const PlanarPose from{0.0, 0.0, 0.0}, behind{-1.0, 0.0, 0.0};
  const OdometryStep step = OdometryStep::between(from, behind);
  EXPECT_NEAR(std::fabs(step.rot1_rad), std::numbers::pi, 1e-12);
  const StepVariances v = step_variances(step, {0.1, 0.0, 0.0, 0.0});
  EXPECT_NEAR(v.rot1, 0.0, 1e-20);
  EXPECT_NEAR(v.rot2, 0.0, 1e-20);
  // A move with no direction of its own is all turn.
  const OdometryStep turn = OdometryStep::between(from, {0.001, 0.0, 0.7});
  EXPECT_EQ(turn.rot1_rad, 0.0);
  EXPECT_NEAR(turn.rot2_rad, 0.7, 1e-12);
}

// The sampled turn, line and turn, read back from each sample, have the step's values as their
// means and the book's variances (Table 5.6) as theirs.
TEST(OdometryMotionModel, TheSamplesMomentsAreTheClosedFormsOfTable5_6) {
  const MotionNoise noise{0.05, 0.02, 0.03, 0.01};
  const PlanarPose from{1.0, -2.0, 0.5};
  const OdometryStep step{0.3, 1.2, -0.2};
  const StepVariances v = step_variances(step, noise);
  EXPECT_NEAR(v.rot1, 0.05 * 0.09 + 0.02 * 1.44, 1e-12);
  EXPECT_NEAR(v.trans, 0.03 * 1.44 + 0.01 * (0.09 + 0.04), 1e-12);
  EXPECT_NEAR(v.rot2, 0.05 * 0.04 + 0.02 * 1.44, 1e-12);
  hal::Random random(7);
  constexpr int kSamples = 40000;
  double sum[3] = {}, sum2[3] = {}, sum_x = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const PlanarPose p = sample_motion(from, step, v, random);
    const double dx = p.x_m - from.x_m, dy = p.y_m - from.y_m;
    const double rot1 = wrap_angle(std::atan2(dy, dx) - from.yaw_rad);
    const double values[3] = {rot1, std::hypot(dx, dy),
                              wrap_angle(p.yaw_rad - from.yaw_rad - rot1)};
    for (int k = 0; k < 3; ++k) sum[k] += values[k], sum2[k] += values[k] * values[k];
    sum_x += dx;
  }
  const double means[3] = {step.rot1_rad, step.trans_m, step.rot2_rad};
  const double variances[3] = {v.rot1, v.trans, v.rot2};
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / kSamples, var = sum2[k] / kSamples - mean * mean;
    EXPECT_NEAR(mean, means[k], 4.0 * std::sqrt(variances[k] / kSamples)) << k;
    // The sample variance of a normal has a standard error of var * sqrt(2 / n): 0.7 % here.
    EXPECT_NEAR(var, variances[k], 4.0 * variances[k] * std::sqrt(2.0 / kSamples)) << k;
  }
  // E[trans cos(yaw + rot1)] with independent normal errors: the cosine shrinks by
  // exp(-var_rot1 / 2).
  const double expected_x =
      step.trans_m * std::cos(from.yaw_rad + step.rot1_rad) * std::exp(-0.5 * v.rot1);
  EXPECT_NEAR(sum_x / kSamples, expected_x, 0.01);
}

// On the omnidirectional model a step keeps its direction in the particle's own frame, and the
// samples' spread along the step, across it and of the turn are the model's variances.
TEST(OdometryMotionModel, TheOmniSamplesSpreadAlongAcrossAndInTurnAsTheirVariances) {
  const MotionNoise noise{0.05, 0.02, 0.03, 0.01, 0.04};
  const PlanarPose from{1.0, -2.0, 0.5};
  const OdometryStep step{1.2, 0.4, -1.0};  // a slant step to the left with a turn of 0.2 rad
  const OmniStepVariances v = omni_step_variances(step, noise);
  EXPECT_NEAR(v.along, 0.03 * 0.16 + 0.01 * 0.04, 1e-12);
  EXPECT_NEAR(v.across, 0.04 * 0.16 + 0.01 * 0.04, 1e-12);
  EXPECT_NEAR(v.turn, 0.05 * 0.04 + 0.02 * 0.16, 1e-12);
  hal::Random random(5);
  const PlanarPose exact = sample_omni_motion(from, step, OmniStepVariances{}, random);
  const PlanarPose expected = step.applied_to(from);
  EXPECT_NEAR(exact.x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(exact.y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(exact.yaw_rad, expected.yaw_rad, 1e-12);
  constexpr int kSamples = 40000;
  const double direction = from.yaw_rad + step.rot1_rad;
  const double c = std::cos(direction), s = std::sin(direction);
  double sum[3] = {}, sum2[3] = {};
  for (int n = 0; n < kSamples; ++n) {
    const PlanarPose p = sample_omni_motion(from, step, v, random);
    const double dx = p.x_m - from.x_m, dy = p.y_m - from.y_m;
    const double values[3] = {c * dx + s * dy, -s * dx + c * dy,
                              wrap_angle(p.yaw_rad - from.yaw_rad)};
    for (int k = 0; k < 3; ++k) sum[k] += values[k], sum2[k] += values[k] * values[k];
  }
  const double means[3] = {step.trans_m, 0.0, 0.2};
  const double variances[3] = {v.along, v.across, v.turn};
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / kSamples, var = sum2[k] / kSamples - mean * mean;
    EXPECT_NEAR(mean, means[k], 4.0 * std::sqrt(variances[k] / kSamples)) << k;
    EXPECT_NEAR(var, variances[k], 4.0 * variances[k] * std::sqrt(2.0 / kSamples)) << k;
  }
}

// A 10 cm step sideways, as an omnidirectional base gives way: to the differential model it is
// two quarter turns, and its turn terms spread the particles by decimetres; the omnidirectional
// model spreads them by the step's own few centimetres.
TEST(OdometryMotionModel, ASideStepSpreadsAnOmniBaseByCentimetresNotDecimetres) {
  const MotionNoise noise{0.05, 0.05, 0.05, 0.05, 0.05};
  const PlanarPose from{0.0, 0.0, 0.0};
  const OdometryStep step = OdometryStep::between(from, {0.0, 0.1, 0.0});
  const StepVariances differential = step_variances(step, noise);
  const OmniStepVariances omni = omni_step_variances(step, noise);
  EXPECT_GT(std::sqrt(differential.trans), 0.3);
  EXPECT_LT(std::sqrt(omni.along), 0.03);
  EXPECT_LT(std::sqrt(omni.across), 0.03);
  EXPECT_LT(std::sqrt(omni.turn), 0.03);
}

}  // namespace
}  // namespace socnav::planner
