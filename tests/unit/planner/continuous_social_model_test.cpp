#include "socnav/planner/continuous_social_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plan_once.hpp"

namespace socnav::planner {
namespace {

using despot::Observation;
using despot::StepRandom;
using Model = ContinuousSocialModel;

// A straight path of 10 m along +x from the origin, 0.75 m of room either side.
std::vector<Model::PathSample> straight_path(float room = 0.75f) {
  std::vector<Model::PathSample> samples;
  for (int n = 0; n <= 100; ++n) samples.push_back({0.1f * n, 0.0f, 0.0f, room, room});
  return samples;
}

Model::State with_person(float x, float y, bool aware, float vx = 0.0f, float vy = 0.0f) {
  Model::State s;
  s.people[0] = {x, y, vx, vy, static_cast<std::uint8_t>(aware), 1};
  return s;
}

class ContinuousSocialModelTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(model_.set_path(straight_path())); }
  Model model_;
};

TEST_F(ContinuousSocialModelTest, MovesAndCostsAsTheGridModelPerSecond) {
  StepRandom rng(1);
  double reward = 0.0;
  Observation obs = 0;
  Model::State s;
  const double scale = 1.5 / (0.75 / 0.22);  // this model's step over the grid's
  EXPECT_FALSE(model_.step(s, rng, Model::kGo, reward, obs));
  EXPECT_NEAR(s.s_m, 0.33, 1e-6);
  EXPECT_NEAR(reward, scale * -2.0, 1e-9);
  EXPECT_FALSE(model_.step(s, rng, Model::kWait, reward, obs));
  EXPECT_NEAR(s.s_m, 0.33, 1e-6);
  EXPECT_NEAR(reward, scale * -102.0, 1e-9);
  EXPECT_FALSE(model_.step(s, rng, Model::kSlow, reward, obs));
  EXPECT_NEAR(s.s_m, 0.495, 1e-6);
  EXPECT_FALSE(model_.step(s, rng, Model::kSideLeft, reward, obs));
  EXPECT_NEAR(s.d_m, 0.35, 1e-6);
  EXPECT_FALSE(model_.step(s, rng, Model::kSideLeft, reward, obs));
  EXPECT_NEAR(s.d_m, 0.70, 1e-6);
  EXPECT_FALSE(model_.step(s, rng, Model::kSideLeft, reward, obs));
  EXPECT_NEAR(s.d_m, 0.75, 1e-6);  // the room the map leaves
  s.s_m = 9.8f;
  EXPECT_TRUE(model_.step(s, rng, Model::kGo, reward, obs));
  EXPECT_NEAR(reward, scale * -2.0 + 2000.0, 1e-9);
}

TEST(ContinuousSocialModelSweep, ARunnerWhoPassesThroughTheRobotWithinAStepCollides) {
  ContinuousModelConfig config;
  config.deviation_mps = 0.0;  // the runner keeps the course exactly
  Model model(config);
  ASSERT_TRUE(model.set_path(straight_path()));
  // From (2, 1.6) at (-2, -1.6) m/s for the 1.5 s step while the robot goes 0.33 m: 2.6 m apart at
  // the start and 1.55 m at the end (farther than R_non_aware), 0.13 m a second into the step.
  Model::State s = with_person(2.0f, 1.6f, false, -2.0f, -1.6f);
  StepRandom rng(5);
  double reward = 0.0;
  Observation obs = 0;
  model.step(s, rng, Model::kGo, reward, obs);
  double x = 0.0, y = 0.0;
  model.position(s.s_m, s.d_m, x, y);
  EXPECT_GT(std::hypot(s.people[0].x_m - x, s.people[0].y_m - y), 1.5);
  const double scale = 1.5 / (0.75 / 0.22);
  EXPECT_NEAR(reward, scale * -2.0 - 4000.0, 1e-9);
}

TEST_F(ContinuousSocialModelTest, SideStepsStopAtTheWall) {
  ASSERT_TRUE(model_.set_path(straight_path(0.2f)));
  StepRandom rng(1);
  double reward = 0.0;
  Observation obs = 0;
  Model::State s;
  model_.step(s, rng, Model::kSideRight, reward, obs);
  EXPECT_NEAR(s.d_m, -0.2, 1e-6);
  double x = 0.0, y = 0.0;
  model_.position(s.s_m, s.d_m, x, y);
  EXPECT_NEAR(y, -0.2, 1e-6);  // to the right of a path heading +x
}

TEST_F(ContinuousSocialModelTest, CollisionRadiiFollowAwareness) {
  EXPECT_TRUE(model_.collides(with_person(1.0f, 0.5f, false), 0.0, 0.0));  // 1.12 m < R_non_aware
  EXPECT_FALSE(model_.collides(with_person(1.0f, 0.5f, true), 0.0, 0.0));  // > R_aware
  EXPECT_TRUE(model_.collides(with_person(0.5f, 0.3f, true), 0.0, 0.0));   // 0.58 m < R_aware
  // Someone unaware 1.17 m away to the front right: too close on the path, not after a step aside.
  EXPECT_TRUE(model_.collides(with_person(1.0f, -0.6f, false), 0.0, 0.0));
  EXPECT_FALSE(model_.collides(with_person(1.0f, -0.6f, false), 0.0, 0.75));
}

TEST_F(ContinuousSocialModelTest, AnAwarePersonDoesNotStepCloseToTheRobot) {
  int close = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    StepRandom rng(k);
    Model::State s = with_person(1.6f, 0.0f, true, -0.6f, 0.0f);  // walking at the robot
    double reward = 0.0;
    Observation obs = 0;
    model_.step(s, rng, Model::kGo, reward, obs);
    double rx = 0.0, ry = 0.0;
    model_.position(s.s_m, s.d_m, rx, ry);
    if (std::hypot(s.people[0].x_m - rx, s.people[0].y_m - ry) < 0.75) ++close;
  }
  EXPECT_EQ(close, 0);
}

TEST_F(ContinuousSocialModelTest, ObservationProbabilitiesSumToOne) {
  const Model::State s = with_person(1.3f, -0.4f, false);
  double total = 0.0;
  Observation rest = 0;
  for (int k = 1; k < Model::kMaxPeople; ++k) rest |= Observation{127} << (8 * k);
  total += model_.observation_probability(s, Model::kGo, rest | 127);  // missed
  for (int code = 0; code < Model::kBins * Model::kBins; ++code) {
    for (int aware = 0; aware < 2; ++aware) {
      total += model_.observation_probability(s, Model::kGo,
                                              rest | static_cast<Observation>(code | (aware << 7)));
    }
  }
  // The floor given to far bins (1e-4 each) adds a little.
  EXPECT_NEAR(total, 1.0, 0.03);
}

// Scripted situations.
TEST_F(ContinuousSocialModelTest, NobodyNearGivesGo) {
  EXPECT_EQ(plan_once(model_, Model::State{}), Model::kGo);
}

TEST_F(ContinuousSocialModelTest, AnUnawarePersonAheadStopsFullSpeed) {
  EXPECT_NE(plan_once(model_, with_person(1.7f, 0.0f, false)), Model::kGo);
}

TEST_F(ContinuousSocialModelTest, TheSamePersonAwareGivesGo) {
  EXPECT_EQ(plan_once(model_, with_person(1.7f, 0.0f, true)), Model::kGo);
}

TEST_F(ContinuousSocialModelTest, TheSameTrialsAndSeedGiveTheSameAction) {
  const Model::State s = with_person(2.5f, 0.3f, false, -0.4f, 0.0f);
  EXPECT_EQ(plan_once(model_, s, 200), plan_once(model_, s, 200));
}

}  // namespace
}  // namespace socnav::planner
