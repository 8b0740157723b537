#include "socnav/planner/people_belief.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "person_reports.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::planner {
namespace {

int slot_of(const PeopleBelief& b, std::uint32_t id) {
  for (int s = 0; s < PeopleBelief::kMaxPeople; ++s) {
    if (b.slot_id(s) == id) return s;
  }
  return -1;
}

class PeopleBeliefTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(belief_->init({})); }
  std::unique_ptr<PeopleBelief> belief_ = std::make_unique<PeopleBelief>();
  hal::Random rng_{7};
};

TEST_F(PeopleBeliefTest, FollowsAWalkerAcrossTheWindowWithoutTheHeap) {
  // A person walking at 0.6 m/s along x for 10 s, reported each 0.1 s cycle.
  const hal::alloc::Scope scope;
  for (int cycle = 0; cycle <= 100; ++cycle) {
    const double x = -3.0 + 0.06 * cycle;
    const PersonReport r = report(4, x, 1.0, 0.6, 0.0, false);
    const auto stats = belief_->update({&r, 1}, 0.1, rng_);
    EXPECT_EQ(stats.reinvigorated, 0u) << "cycle " << cycle;
    double mx = 0.0, my = 0.0;
    belief_->mean_position(slot_of(*belief_, 4), mx, my);
    EXPECT_NEAR(mx, x, 0.1) << "cycle " << cycle;
    EXPECT_NEAR(my, 1.0, 0.1) << "cycle " << cycle;
  }
  EXPECT_EQ(scope.allocations(), 0u);
  std::array<PeopleBelief::Hypothesis, 100> drawn{};
  belief_->sample(drawn, rng_);
  double vx = 0.0;
  for (const auto& h : drawn)
    vx += h[static_cast<std::size_t>(slot_of(*belief_, 4))].vx_mps / drawn.size();
  EXPECT_NEAR(vx, 0.6, 0.1);
}

TEST_F(PeopleBeliefTest, AwarenessFollowsGButNotAtOnce) {
  const PersonReport unaware = report(1, 0.0, 0.0, 0.0, 0.0, false);
  for (int cycle = 0; cycle < 100; ++cycle) belief_->update({&unaware, 1}, 0.1, rng_);
  EXPECT_LT(belief_->aware_probability(slot_of(*belief_, 1)), 0.1);
  // G turns +1 (the person has looked at the robot long enough): one cycle is a tempered piece
  // of evidence; a planning step's worth of cycles makes it the likelier state.
  const PersonReport aware = report(1, 0.0, 0.0, 0.0, 0.0, true);
  belief_->update({&aware, 1}, 0.1, rng_);
  EXPECT_LT(belief_->aware_probability(slot_of(*belief_, 1)), 0.5);
  for (int cycle = 0; cycle < 100; ++cycle) belief_->update({&aware, 1}, 0.1, rng_);
  EXPECT_GT(belief_->aware_probability(slot_of(*belief_, 1)), 0.8);
}

TEST_F(PeopleBeliefTest, NewAndLostTracksChangeOnlyTheirSlot) {
  const PersonReport a = report(1, 0.0, 0.0, 0.0, 0.0, true);
  for (int cycle = 0; cycle < 50; ++cycle) belief_->update({&a, 1}, 0.1, rng_);
  const int slot_a = slot_of(*belief_, 1);
  const double aware_a = belief_->aware_probability(slot_a);
  // A second person appears: a slot of its own; the first keeps what the belief knew of it.
  const PersonReport both[] = {a, report(2, 2.0, 0.0, 0.0, 0.0, false)};
  const auto born = belief_->update(both, 0.1, rng_);
  EXPECT_EQ(born.births, 1u);
  EXPECT_NE(slot_of(*belief_, 2), slot_a);
  EXPECT_EQ(slot_of(*belief_, 1), slot_a);
  EXPECT_NEAR(belief_->aware_probability(slot_a), aware_a, 0.05);
  // The first is lost: its slot is freed; the second's stays.
  const int slot_b = slot_of(*belief_, 2);
  const auto lost = belief_->update({&both[1], 1}, 0.1, rng_);
  EXPECT_EQ(lost.losses, 1u);
  EXPECT_EQ(slot_of(*belief_, 1), -1);
  EXPECT_EQ(slot_of(*belief_, 2), slot_b);
  std::array<PeopleBelief::Hypothesis, 20> drawn{};
  belief_->sample(drawn, rng_);
  for (const auto& h : drawn) {
    EXPECT_EQ(h[static_cast<std::size_t>(slot_a)].present, 0);
    EXPECT_EQ(h[static_cast<std::size_t>(slot_b)].present, 1);
  }
}

TEST_F(PeopleBeliefTest, AJumpNoParticleExplainsRedrawsThatPersonAndIsCounted) {
  const PersonReport here = report(3, 0.0, 0.0, 0.0, 0.0, false);
  for (int cycle = 0; cycle < 20; ++cycle) belief_->update({&here, 1}, 0.1, rng_);
  const PersonReport there =
      report(3, 4.0, 0.0, 0.0, 0.0, false);  // 4 m in a cycle: a re-association
  const auto stats = belief_->update({&there, 1}, 0.1, rng_);
  EXPECT_EQ(stats.reinvigorated, 1u);
  EXPECT_EQ(belief_->depletions(), 1u);
  double mx = 0.0, my = 0.0;
  belief_->mean_position(slot_of(*belief_, 3), mx, my);
  EXPECT_NEAR(mx, 4.0, 0.1);
}

TEST_F(PeopleBeliefTest, TheSameSeedGivesTheSameBelief) {
  auto other = std::make_unique<PeopleBelief>();
  ASSERT_TRUE(other->init({}));
  hal::Random rng_other{7};
  const PersonReport r = report(5, 1.0, 2.0, 0.3, -0.2, true);
  for (int cycle = 0; cycle < 30; ++cycle) {
    belief_->update({&r, 1}, 0.1, rng_);
    other->update({&r, 1}, 0.1, rng_other);
  }
  double x1, y1, x2, y2;
  belief_->mean_position(0, x1, y1);
  other->mean_position(0, x2, y2);
  EXPECT_EQ(x1, x2);
  EXPECT_EQ(y1, y2);
}

TEST(PeopleBelief, ABrokenConfigurationIsRefused) {
  PeopleBelief b;
  PeopleBeliefConfig c;
  c.particles = 0;
  EXPECT_FALSE(b.init(c));
  c = {};
  c.awareness_error = 0.6;
  EXPECT_FALSE(b.init(c));
}

}  // namespace
}  // namespace socnav::planner
