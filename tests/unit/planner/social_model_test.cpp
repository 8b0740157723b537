#include "socnav/planner/social_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "plan_once.hpp"

namespace socnav::planner {
namespace {

using despot::Observation;
using despot::StepRandom;

// A straight corridor of 14 cells along +i from (0, 0).
std::vector<GridCell> straight_path() {
  std::vector<GridCell> cells;
  for (int i = 0; i < 14; ++i) cells.push_back({i, 0});
  return cells;
}

SocialModel::State with_person(int i, int j, bool aware, int vi = 0, int vj = 0) {
  SocialModel::State s;
  s.people[0] = {static_cast<std::int16_t>(i),     static_cast<std::int16_t>(j),
                 static_cast<std::int8_t>(vi),     static_cast<std::int8_t>(vj),
                 static_cast<std::uint8_t>(aware), 1};
  return s;
}

int plan(const SocialModel& model, const SocialModel::State& start) {
  return plan_once(model, start);
}

class SocialModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = straight_path();
    ASSERT_TRUE(model_.set_path(path));
  }
  SocialModel model_;
};

TEST_F(SocialModelTest, RewardsFollowThePaper) {
  StepRandom rng(1);
  double reward = 0.0;
  Observation obs = 0;
  SocialModel::State s;
  EXPECT_FALSE(model_.step(s, rng, SocialModel::kGo, reward, obs));
  EXPECT_EQ(s.index, 1);
  EXPECT_DOUBLE_EQ(reward, -2.0);
  EXPECT_FALSE(model_.step(s, rng, SocialModel::kWait, reward, obs));
  EXPECT_EQ(s.index, 1);
  EXPECT_DOUBLE_EQ(reward, -102.0);
  s.index = 12;
  EXPECT_TRUE(model_.step(s, rng, SocialModel::kGo, reward, obs));
  EXPECT_DOUBLE_EQ(reward, 1998.0);
  // Within R_non_aware (1.5 m) of an unaware person, but not of an aware one (R_aware 0.75 m).
  EXPECT_TRUE(model_.collides(with_person(2, 1, false), 1));  // 1.06 m
  EXPECT_FALSE(model_.collides(with_person(2, 1, true), 1));
  EXPECT_TRUE(model_.collides(with_person(1, 0, true), 1));    // the same cell
  EXPECT_FALSE(model_.collides(with_person(3, 0, false), 1));  // 1.5 m: not closer than rho
}

TEST(SocialModelWalker, AnUnawareWalkerOnACourseIsKeptRWalkerAway) {
  SocialModelConfig config;
  config.deviation = 0.0;  // the walker keeps its course exactly
  SocialModel model(config);
  const auto path = straight_path();
  ASSERT_TRUE(model.set_path(path));
  EXPECT_DOUBLE_EQ(model.collision_radius_m(with_person(0, 0, false, -2, 2).people[0]), 1.1);
  EXPECT_DOUBLE_EQ(model.collision_radius_m(with_person(0, 0, true, -2, 2).people[0]), 0.75);
  EXPECT_DOUBLE_EQ(model.collision_radius_m(with_person(0, 0, false, 1, 1).people[0]), 1.5);
  // Two cells ahead, walking off the path two cells a step while the robot goes (0, 0) -> (1, 0):
  // 1.5 m apart at the start and 1.68 m at the end, 1.34 m at the closest. Within R_non_aware,
  // beyond R_walker: the robot may go on.
  StepRandom rng(5);
  double reward = 0.0;
  Observation obs = 0;
  SocialModel::State leaving = with_person(2, 0, false, 0, 2);
  model.step(leaving, rng, SocialModel::kGo, reward, obs);
  EXPECT_DOUBLE_EQ(reward, -2.0);
  SocialModelConfig paper = config;
  paper.walker_radius_m = paper.non_aware_radius_m;
  SocialModel as_paper(paper);
  ASSERT_TRUE(as_paper.set_path(path));
  leaving = with_person(2, 0, false, 0, 2);
  as_paper.step(leaving, rng, SocialModel::kGo, reward, obs);
  EXPECT_DOUBLE_EQ(reward, -2.0 - 4000.0);
  // Whole cells apart, the ends of a step are 1.06 or 1.5 m: both radii judge them alike.
  EXPECT_TRUE(model.collides(with_person(2, 1, false, 2, 0), 1));   // 1.06 m
  EXPECT_FALSE(model.collides(with_person(3, 0, false, 2, 0), 1));  // 1.5 m
  EXPECT_FALSE(model.collides(with_person(2, 1, true, 2, 0), 1));   // aware: R_aware
}

TEST_F(SocialModelTest, AnAwarePersonYieldsTheRobotsCell) {
  int entered = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    StepRandom rng(k);
    SocialModel::State s = with_person(2, 0, true, -1, 0);  // walking into the robot's next cell
    double reward = 0.0;
    Observation obs = 0;
    model_.step(s, rng, SocialModel::kGo, reward, obs);
    if (s.people[0].i == 1 && s.people[0].j == 0) ++entered;
  }
  EXPECT_EQ(entered, 0);
  int unaware_entered = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    StepRandom rng(k);
    SocialModel::State s = with_person(2, 0, false, -1, 0);
    double reward = 0.0;
    Observation obs = 0;
    model_.step(s, rng, SocialModel::kGo, reward, obs);
    if (s.people[0].i == 1 && s.people[0].j == 0) ++unaware_entered;
  }
  EXPECT_GT(unaware_entered, 1500);  // walks on, 80 % plus deviations that land there
}

TEST(SocialModelSweep, AWalkerWhoPassesThroughTheRobotWithinAStepCollides) {
  // No deviations: the walker keeps its course exactly.
  SocialModelConfig config;
  config.deviation = 0.0;
  SocialModel model(config);
  const auto path = straight_path();
  ASSERT_TRUE(model.set_path(path));
  // Walking (-3, -3) cells a step from (2, 2) while the robot goes (0, 0) -> (1, 0): at the ends
  // 2.1 and 1.7 m apart, farther than R_non_aware (1.5 m), but half way through the step the
  // walker passes 0.3 m from the robot.
  SocialModel::State s = with_person(2, 2, false, -3, -3);
  StepRandom rng(5);
  double reward = 0.0;
  Observation obs = 0;
  model.step(s, rng, SocialModel::kGo, reward, obs);
  EXPECT_EQ(s.people[0].i, -1);
  EXPECT_GT(0.75 * std::hypot(s.people[0].i - 1, s.people[0].j - 0), 1.5);
  EXPECT_DOUBLE_EQ(reward, -2.0 - 4000.0);
  // The same walker one row further off passes no nearer than 1.5 m: no penalty.
  SocialModel::State far = with_person(2, 5, false, -3, -3);
  model.step(far, rng, SocialModel::kGo, reward, obs);
  EXPECT_DOUBLE_EQ(reward, -2.0);
}

TEST_F(SocialModelTest, ObservationsMatchTheirProbability) {
  const SocialModel::State s = with_person(3, 1, false);
  const Observation exact = model_.exact_observation(s);
  EXPECT_NEAR(model_.observation_probability(s, SocialModel::kGo, exact), 0.95 * 0.8 * 0.9, 1e-12);
  // Nobody reported for a person who is there: the miss rate; a report of nobody for nobody: 1.
  Observation none = 0;
  for (int k = 0; k < SocialModel::kMaxPeople; ++k) none |= Observation{127} << (8 * k);
  EXPECT_NEAR(model_.observation_probability(s, SocialModel::kGo, none), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(model_.observation_probability(SocialModel::State{}, SocialModel::kGo, none),
                   1.0);
  // People who walk out of the 10 x 10 window are gone.
  StepRandom rng(3);
  SocialModel::State leaving = with_person(5, 0, false, 0, 3);
  double reward = 0.0;
  Observation obs = 0;
  for (int t = 0; t < 4; ++t) model_.step(leaving, rng, SocialModel::kWait, reward, obs);
  EXPECT_EQ(leaving.people[0].present, 0);
}

// The scripted situations of the paper's planner.
TEST_F(SocialModelTest, NobodyNearGivesGo) {
  EXPECT_EQ(plan(model_, SocialModel::State{}), SocialModel::kGo);
}

TEST_F(SocialModelTest, AnUnawarePersonAheadGivesWait) {
  EXPECT_EQ(plan(model_, with_person(2, 0, false)), SocialModel::kWait);
}

TEST_F(SocialModelTest, TheSamePersonAwareGivesGo) {
  EXPECT_EQ(plan(model_, with_person(2, 0, true)), SocialModel::kGo);
}

}  // namespace
}  // namespace socnav::planner
