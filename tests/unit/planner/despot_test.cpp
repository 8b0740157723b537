#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/planner/despot/despot_solver.hpp"
#include "socnav/planner/despot/laser_tag.hpp"
#include "socnav/planner/despot/particle_belief.hpp"
#include "socnav/planner/despot/rock_sample.hpp"
#include "socnav/planner/despot/tag.hpp"

namespace socnav::planner::despot {
namespace {

// A hidden coin and a sensor that reads it right with probability 0.85: the posterior after a
// reads of heads and b of tails is 0.85^a 0.15^b / (0.85^a 0.15^b + 0.15^a 0.85^b).
struct CoinModel {
  struct State {
    bool heads = false;
  };
  int num_actions() const { return 1; }
  double discount() const { return 0.95; }
  bool step(State& s, StepRandom& rng, int, double& reward, Observation& obs) const {
    reward = 0.0;
    const bool correct = rng.uniform() < 0.85;
    obs = (s.heads == correct) ? 1 : 0;
    return false;
  }
  double observation_probability(const State& s, int, Observation obs) const {
    return (obs == 1) == s.heads ? 0.85 : 0.15;
  }
  State sample_initial(StepRandom& rng) const { return State{rng.below(2) == 1}; }
  double upper_bound(const State&) const { return 0.0; }
  int default_action(std::span<const Particle<State>>) const { return 0; }
};

TEST(ParticleBelief, ConvergesToTheClosedFormPosterior) {
  CoinModel model;
  ParticleBelief<CoinModel> belief;
  ASSERT_TRUE(belief.init(model, 20'000));
  hal::Random rng(3);
  belief.reset(rng);
  const Observation reads[] = {1, 1, 0, 1, 1, 1, 0, 1};  // 6 heads, 2 tails
  for (Observation o : reads) ASSERT_TRUE(belief.update(0, o, rng));
  double heads = 0.0;
  for (const auto& p : belief.particles()) heads += p.state.heads ? p.weight : 0.0;
  const double h = std::pow(0.85, 6) * std::pow(0.15, 2);
  const double t = std::pow(0.15, 6) * std::pow(0.85, 2);
  EXPECT_NEAR(heads, h / (h + t), 0.01);
}

TEST(ParticleBelief, RecoversFromDepletion) {
  Tag tag;
  ParticleBelief<Tag> belief;
  ASSERT_TRUE(belief.init(tag, 100));
  std::vector<Tag::State> states(100, Tag::State{0, 28});
  belief.assign(states);
  hal::Random rng(1);
  // An observation no particle can produce: the robot reported in the opponent's cell.
  EXPECT_FALSE(belief.update(Tag::kNorth, Tag::observe(Tag::State{27, 27}), rng));
  EXPECT_EQ(belief.depletions(), 1u);
  EXPECT_EQ(belief.size(), 100u);
}

TEST(TagModel, HasThePublishedMapAndRewards) {
  Tag tag;
  EXPECT_EQ(tag.cell_at(9, 1), 19);
  EXPECT_EQ(tag.cell_at(5, 4), 26);
  EXPECT_EQ(tag.cell_at(4, 2), -1);  // outside the corridor
  EXPECT_EQ(tag.move(tag.cell_at(0, 0), Tag::kWest), tag.cell_at(0, 0));
  EXPECT_EQ(tag.move(tag.cell_at(5, 1), Tag::kNorth), tag.cell_at(5, 2));
  EXPECT_EQ(tag.distance(tag.cell_at(0, 0), tag.cell_at(7, 4)), 11);

  StepRandom rng(5);
  double reward = 0.0;
  Observation obs = 0;
  Tag::State same{3, 3};
  EXPECT_TRUE(tag.step(same, rng, Tag::kTag, reward, obs));
  EXPECT_EQ(reward, 10.0);
  Tag::State apart{0, 19};
  EXPECT_FALSE(tag.step(apart, rng, Tag::kTag, reward, obs));
  EXPECT_EQ(reward, -10.0);
  EXPECT_FALSE(tag.step(apart, rng, Tag::kEast, reward, obs));
  EXPECT_EQ(reward, -1.0);
  EXPECT_EQ(obs, Tag::observe(apart));
}

TEST(TagModel, TheOpponentMovesAwayFourTimesInFive) {
  Tag tag;
  int stayed = 0, away_x = 0, closer = 0;
  for (std::uint64_t k = 0; k < 10'000; ++k) {
    StepRandom rng(k);
    Tag::State s{static_cast<std::uint8_t>(tag.cell_at(0, 0)),
                 static_cast<std::uint8_t>(tag.cell_at(4, 1))};
    double reward = 0.0;
    Observation obs = 0;
    tag.step(s, rng, Tag::kTag, reward, obs);  // the robot stays
    const int x = tag.x_of(s.opponent), y = tag.y_of(s.opponent);
    if (x == 4 && y == 1) ++stayed;  // stayed, or its y move (north) was blocked
    if (x == 5) ++away_x;
    if (x < 4) ++closer;
  }
  EXPECT_EQ(closer, 0);
  EXPECT_NEAR(away_x / 10'000.0, 0.4, 0.02);
  EXPECT_NEAR(stayed / 10'000.0, 0.6, 0.02);  // 0.2 stays + 0.4 north, blocked at (4, 2)
}

// The upper bound is the game's value with the opponent in sight: it satisfies Bellman's
// equation, and no policy that sees the opponent (here: chase along shortest paths) beats it.
// The robot in the map's bottom-left corner, the opponent far off at (7, 4).
Tag::State corner_start(const Tag& tag) {
  return {static_cast<std::uint8_t>(tag.cell_at(0, 0)),
          static_cast<std::uint8_t>(tag.cell_at(7, 4))};
}

// The mean discounted return of 4000 games with the opponent in sight from `start`, the robot
// moving by `policy(robot, opponent)` (seeded: the same games for every policy).
template <typename Policy>
double seen_game_return(const Tag& tag, Tag::State start, Policy policy) {
  double mean = 0.0;
  constexpr int kRuns = 4000;
  for (int run = 0; run < kRuns; ++run) {
    StepRandom rng(static_cast<std::uint64_t>(run));
    Tag::State s = start;
    double value = 0.0, discount = 1.0, reward = 0.0;
    Observation obs = 0;
    for (int t = 0; t < 200; ++t, discount *= 0.95) {
      const bool ended = tag.step(s, rng, policy(s.robot, s.opponent), reward, obs);
      value += discount * reward;
      if (ended) break;
    }
    mean += value / kRuns;
  }
  return mean;
}

TEST(TagModel, TheUpperBoundIsTheValueOfTheGameInSight) {
  const Tag tag;
  const TagFloor& floor = tag.floor();
  double residual = 0.0;
  for (int r = 0; r < Tag::kCells; ++r) {
    for (int o = 0; o < Tag::kCells; ++o) {
      double best = r == o ? 10.0 : -1e9;
      for (int a = 0; a < Tag::kTag; ++a) {
        double expected = 0.0;
        for (int i = 0; i < TagFloor::kOpponentOutcomes; ++i) {
          expected += floor.upper_bound(floor.move(r, a), floor.opponent_after(r, o, i)) / 5.0;
        }
        best = std::max(best, -1.0 + 0.95 * expected);
      }
      if (r != o) {
        double expected = 0.0;
        for (int i = 0; i < TagFloor::kOpponentOutcomes; ++i) {
          expected += floor.upper_bound(r, floor.opponent_after(r, o, i)) / 5.0;
        }
        best = std::max(best, -10.0 + 0.95 * expected);
      }
      residual = std::max(residual, std::abs(best - floor.upper_bound(r, o)));
    }
  }
  EXPECT_LT(residual, 1e-4);
  const Tag::State start = corner_start(tag);
  const double mean =
      seen_game_return(tag, start, [&](int r, int o) { return floor.toward(r, o); });
  EXPECT_LE(mean, tag.upper_bound(start) + 0.05);
  EXPECT_GT(mean, tag.upper_bound(start) - 2.0);  // and chasing comes close to it
}

// The seen game's greedy move is optimal there: played out it earns the game's value (what the
// default policy chases the likeliest cell with), more than walking toward where the opponent is.
TEST(TagModel, TheSeenGamesMoveEarnsItsValue) {
  const Tag tag;
  const TagFloor& floor = tag.floor();
  for (int c = 0; c < Tag::kCells; ++c) EXPECT_EQ(floor.seen_move(c, c), Tag::kTag);
  const Tag::State start = corner_start(tag);
  const double cornering =
      seen_game_return(tag, start, [&](int r, int o) { return floor.seen_move(r, o); });
  const double following =
      seen_game_return(tag, start, [&](int r, int o) { return floor.toward(r, o); });
  EXPECT_NEAR(cornering, tag.upper_bound(start), 0.15);  // 4000 runs: a standard error near 0.05
  EXPECT_GT(cornering, following);
}

TEST(RockSampleModel, FollowsTheRulesOfSmithAndSimmons) {
  auto made = RockSample::make(7, 8);
  ASSERT_TRUE(made);
  const RockSample& rs = made.value();
  EXPECT_EQ(rs.num_actions(), 13);
  EXPECT_EQ(rs.rock_at(2, 0), 0);
  EXPECT_EQ(rs.rock_at(1, 6), 7);
  StepRandom rng(1);
  double reward = 0.0;
  Observation obs = 0;
  RockSample::State s{2, 0, 0b1};  // on rock 0, which is good
  EXPECT_FALSE(rs.step(s, rng, RockSample::kSample, reward, obs));
  EXPECT_EQ(reward, 10.0);
  EXPECT_EQ(s.good & 1u, 0u);  // sampled: now bad
  EXPECT_FALSE(rs.step(s, rng, RockSample::kSample, reward, obs));
  EXPECT_EQ(reward, -10.0);
  RockSample::State nowhere{1, 1, 0};
  EXPECT_FALSE(rs.step(nowhere, rng, RockSample::kSample, reward, obs));
  EXPECT_EQ(reward, -100.0);
  RockSample::State west{0, 3, 0};
  EXPECT_FALSE(rs.step(west, rng, RockSample::kWest, reward, obs));
  EXPECT_EQ(reward, -100.0);
  EXPECT_EQ(west.x, 0);
  RockSample::State exit{6, 3, 0};
  EXPECT_TRUE(rs.step(exit, rng, RockSample::kEast, reward, obs));
  EXPECT_EQ(reward, 10.0);
  // The sensor is exact on the rock and tends to a coin toss far away.
  EXPECT_DOUBLE_EQ(rs.check_accuracy(RockSample::State{2, 0, 0}, 0), 1.0);
  EXPECT_NEAR(rs.check_accuracy(RockSample::State{2, 20, 0}, 0), 0.75, 1e-12);
  EXPECT_FALSE(RockSample::make(5, 5));
}

// With the rocks known (one particle) the default policy's tour is the known-rocks MDP's optimal
// one, so its value is the upper bound: the two meet.
TEST(RockSampleModel, WithTheRocksKnownTheDefaultPolicyIsTheMdpOptimum) {
  for (const int side : {7, 11}) {
    auto made = RockSample::make(side, side == 7 ? 8 : 11);
    ASSERT_TRUE(made);
    const RockSample& rs = made.value();
    hal::Random rng(static_cast<std::uint64_t>(side));
    for (int n = 0; n < 200; ++n) {
      RockSample::State s{static_cast<std::int8_t>(rng.below(static_cast<std::uint32_t>(side))),
                          static_cast<std::int8_t>(rng.below(static_cast<std::uint32_t>(side))),
                          static_cast<std::uint16_t>(rng.below(1u << rs.rocks()))};
      const Particle<RockSample::State> known[] = {{s, 1.0, 0}};
      EXPECT_NEAR(rs.analytic_default(known).value, rs.upper_bound(s), 1e-3)
          << "side " << side << " at (" << int{s.x} << ", " << int{s.y} << "), rocks " << s.good;
    }
  }
}

// The tree's particles weigh the same, and the default policy counts their good rocks a byte
// per rock; split one particle in two halves (the weighted sums then) and nothing may change,
// past the 255 particles a byte holds.
TEST(RockSampleModel, TheDefaultPolicyCountsEqualParticlesAsItWeighsUnequalOnes) {
  auto made = RockSample::make(11, 11);
  ASSERT_TRUE(made);
  const RockSample& rs = made.value();
  hal::Random rng(9);
  std::vector<Particle<RockSample::State>> equal;
  for (std::uint32_t i = 0; i < 600; ++i) {
    StepRandom r(rng.next_u64());
    RockSample::State s = rs.sample_initial(r);
    s.good = static_cast<std::uint16_t>(s.good & (i % 3 == 0 ? 0x7ffu : 0x555u));  // lean
    equal.push_back({s, 1.0 / 600, i});
  }
  std::vector<Particle<RockSample::State>> halves = equal;
  halves[0].weight /= 2;
  halves.push_back(halves[0]);
  const ValuedAction counted = rs.analytic_default(equal);
  const ValuedAction weighed = rs.analytic_default(halves);
  EXPECT_EQ(counted.action, weighed.action);
  EXPECT_NEAR(counted.value, weighed.value, 1e-9);
}

// The default policy's value is one a policy earns on the scenarios: its moves and samples are
// deterministic, and its checks are made standing on the rock, where they are exact. Played
// closed-loop (each group of scenarios that saw the same thing asks it again), it earns at least
// that value: taken again from where it leads it can only find its own plan's rest or better.
TEST(RockSampleModel, TheDefaultPolicyEarnsAtLeastItsValueWhenPlayed) {
  auto made = RockSample::make(11, 11);
  ASSERT_TRUE(made);
  const RockSample& rs = made.value();
  using Group = std::vector<Particle<RockSample::State>>;
  Group start;
  hal::Random rng(5);
  for (std::uint32_t i = 0; i < 40; ++i) {
    StepRandom r(rng.next_u64());
    start.push_back({rs.sample_initial(r), 1.0 / 40, i});
  }
  const ValuedAction planned = rs.analytic_default(start);
  std::vector<Group> groups{start};
  double earned = 0.0, discount = 1.0;
  bool checked = false;
  for (int step = 0; step < 300 && !groups.empty(); ++step) {
    std::vector<Group> next;
    for (const Group& g : groups) {
      const int action = rs.analytic_default(g).action;
      checked |= action >= RockSample::kFirstCheck;
      Group saw_good, saw_other;
      for (auto p : g) {
        StepRandom r(p.scenario * 1000u + static_cast<std::uint32_t>(step));
        double reward = 0.0;
        Observation obs = 0;
        const bool ended = rs.step(p.state, r, action, reward, obs);
        earned += p.weight * discount * reward;
        if (!ended) (obs == RockSample::kGood ? saw_good : saw_other).push_back(p);
      }
      for (Group* h : {&saw_good, &saw_other}) {
        if (!h->empty()) next.push_back(std::move(*h));
      }
    }
    groups = std::move(next);
    discount *= rs.discount();
  }
  EXPECT_TRUE(groups.empty());
  EXPECT_TRUE(checked);  // the rocks are unknown: it learns them where it stands
  EXPECT_GE(earned, planned.value - 1e-9);
  EXPECT_GT(planned.value, 10.0 * std::pow(rs.discount(), 10));  // better than leaving at once
}

template <typename M>
std::vector<typename M::State> start_states(const M& model, std::uint32_t k, std::uint64_t seed) {
  StepRandom truth_rng(seed);
  const typename M::State truth = model.sample_initial(truth_rng);
  std::vector<typename M::State> states(k);
  for (std::uint32_t i = 0; i < k; ++i) {
    StepRandom r(seed * 1000 + i);
    states[i] = model.initial_belief_particle(truth, r);
  }
  return states;
}

// Tag searches small enough for the suite under qemu.
SolverConfig small_tag_config() {
  SolverConfig config;
  config.scenarios = 50;
  config.search_depth = 40;
  return config;
}

TEST(DespotSolver, BoundsStayOrderedAndTheSameSeedGivesTheSameTree) {
  Tag tag;
  const SolverConfig config = small_tag_config();
  auto a = std::make_unique<Solver<Tag>>();
  auto b = std::make_unique<Solver<Tag>>();
  ASSERT_TRUE(a->init(tag, config));
  ASSERT_TRUE(b->init(tag, config));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto starts = start_states(tag, 50, seed);
    SearchLimits limits;
    limits.max_trials = 30;
    SearchStats sa, sb;
    const ValuedAction x = a->search(starts, seed, limits, sa);
    const ValuedAction y = b->search(starts, seed, limits, sb);
    EXPECT_TRUE(a->bounds_consistent());
    EXPECT_LE(sa.root_lower, sa.root_upper + 1e-9);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(x.value, y.value);  // bit for bit
    EXPECT_EQ(sa.vnodes, sb.vnodes);
    EXPECT_EQ(sa.trials, 30u);
  }
}

// Two solvers' searches from the same starts, seed and 40 trials: for comparing two settings.
template <typename M>
void search_both(Solver<M>& first, Solver<M>& second, const M& model, std::uint32_t scenarios,
                 std::uint64_t seed, ValuedAction& x, ValuedAction& y, SearchStats& a,
                 SearchStats& b) {
  const auto starts = start_states(model, scenarios, seed);
  SearchLimits limits;
  limits.max_trials = 40;
  x = first.search(starts, seed, limits, a);
  y = second.search(starts, seed, limits, b);
}

// The children of a node's first action take their lower bounds from the node's own rollout;
// the tree and its bounds are those of rolling each child out afresh (to rounding).
template <typename M>
void expect_reuse_changes_nothing(const M& model, SolverConfig config) {
  auto reusing = std::make_unique<Solver<M>>();
  auto fresh = std::make_unique<Solver<M>>();
  ASSERT_TRUE(reusing->init(model, config));
  config.reuse_rollouts = false;
  ASSERT_TRUE(fresh->init(model, config));
  std::uint32_t reused = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    ValuedAction x, y;
    SearchStats a, b;
    search_both(*reusing, *fresh, model, config.scenarios, seed, x, y, a, b);
    EXPECT_EQ(x.action, y.action);
    EXPECT_NEAR(a.root_lower, b.root_lower, 1e-9);
    EXPECT_NEAR(a.root_upper, b.root_upper, 1e-9);
    EXPECT_EQ(a.vnodes, b.vnodes);
    EXPECT_EQ(b.reused_rollouts, 0u);
    reused += a.reused_rollouts;
  }
  EXPECT_GT(reused, 0u);
}

TEST(DespotSolver, ReusedRolloutsGiveTheBoundsOfFreshOnes) {
  expect_reuse_changes_nothing(Tag{}, small_tag_config());
  SolverConfig laser = small_tag_config();
  laser.scenarios = 30;
  expect_reuse_changes_nothing(LaserTag{}, laser);
}

// Children whose particles go into the pool only when they are expanded: the same tree, the
// same bounds and the same answer as writing every child's at once, from far fewer particles.
template <typename M>
void expect_lazy_particles_change_nothing(const M& model, SolverConfig config) {
  auto lazy = std::make_unique<Solver<M>>();
  auto eager = std::make_unique<Solver<M>>();
  config.reuse_rollouts = false;  // which keeps a value per tree particle: eager then
  config.lazy_particles = true;
  ASSERT_TRUE(lazy->init(model, config));
  config.lazy_particles = false;
  ASSERT_TRUE(eager->init(model, config));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    ValuedAction x, y;
    SearchStats a, b;
    search_both(*lazy, *eager, model, config.scenarios, seed, x, y, a, b);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(a.root_lower, b.root_lower);
    EXPECT_EQ(a.root_upper, b.root_upper);
    EXPECT_EQ(a.vnodes, b.vnodes);
    EXPECT_EQ(a.trials, b.trials);
    EXPECT_LT(3 * a.tree_particles, b.tree_particles);
    EXPECT_TRUE(lazy->bounds_consistent());
  }
}

TEST(DespotSolver, ParticlesWrittenAtExpansionGiveTheTreeOfParticlesWrittenAtOnce) {
  auto rs = RockSample::make(7, 8);
  ASSERT_TRUE(rs);
  SolverConfig config;
  config.scenarios = 100;
  expect_lazy_particles_change_nothing(rs.value(), config);
  expect_lazy_particles_change_nothing(Tag{}, small_tag_config());
}

TEST(DespotSolver, ALargeLambdaPrunesThePolicyToTheDefault) {
  auto made = RockSample::make(7, 8);
  const RockSample& rs = made.value();
  SolverConfig config;
  config.scenarios = 100;
  auto solver = std::make_unique<Solver<RockSample>>();
  const auto starts = start_states(rs, 100, 4);
  SearchLimits limits;
  limits.max_trials = 200;
  SearchStats stats;
  ASSERT_TRUE(solver->init(rs, config));
  (void)solver->search(starts, 4, limits, stats);
  const std::uint32_t free_size = solver->policy_size();
  config.lambda = 1.0;  // each policy node must earn 1.0 of weighted value
  ASSERT_TRUE(solver->init(rs, config));
  (void)solver->search(starts, 4, limits, stats);
  EXPECT_TRUE(solver->bounds_consistent());
  const std::uint32_t pruned = solver->policy_size();
  EXPECT_LT(pruned, free_size);
  // A policy of n nodes costs lambda * n and must beat the one-node default policy, so n is at
  // most 1 + (the most RS(7,8) can pay: 8 good rocks and the exit, 90) / lambda.
  EXPECT_LE(pruned, 1 + static_cast<std::uint32_t>(90.0 / config.lambda));
}

// A die of `faces` faces seen for free on the first step, then guessed (+1 right, -1 wrong, the
// end). The default policy guesses its set's likeliest face: split by what was seen, each branch
// guesses right.
struct PeekModel {
  struct State {
    std::uint8_t face = 0;
    bool seen = false;
  };
  int faces = 2;
  int num_actions() const { return faces; }  // guess face a
  double discount() const { return 0.95; }
  bool step(State& s, StepRandom&, int action, double& reward, Observation& obs) const {
    obs = s.face;
    if (!s.seen) {
      s.seen = true;
      reward = 0.0;
      return false;
    }
    reward = action == s.face ? 1.0 : -1.0;
    return true;
  }
  double observation_probability(const State& s, int, Observation obs) const {
    return obs == s.face ? 1.0 : 0.0;
  }
  State sample_initial(StepRandom& rng) const {
    return State{static_cast<std::uint8_t>(rng.below(static_cast<std::uint32_t>(faces))), false};
  }
  double upper_bound(const State&) const { return 1.0; }
  int default_action(std::span<const Particle<State>> particles) const {
    std::array<double, 16> mass{};
    for (const auto& p : particles) mass[p.state.face] += p.weight;
    return static_cast<int>(std::max_element(mass.begin(), mass.begin() + faces) - mass.begin());
  }
};

// The root's lower bound (no trials: its default policy's rollout) with rollouts split or blind.
double peek_root_lower(const PeekModel& model, std::span<const PeekModel::State> starts,
                       bool split) {
  SearchLimits no_trials;
  no_trials.max_trials = 0;
  SearchStats stats;
  auto solver = std::make_unique<Solver<PeekModel>>();
  SolverConfig config;
  config.scenarios = static_cast<std::uint32_t>(starts.size());
  config.split_rollouts = split;
  EXPECT_TRUE(solver->init(model, config));
  (void)solver->search(starts, 1, no_trials, stats);
  return stats.root_lower;
}

TEST(DespotSolver, SplitRolloutsFollowEachObservationBranch) {
  const PeekModel coin{2};
  std::vector<PeekModel::State> starts(10);
  for (std::size_t i = 0; i < starts.size(); ++i) starts[i].face = i < 7 ? 1 : 0;
  EXPECT_NEAR(peek_root_lower(coin, starts, true), 0.95 * 1.0, 1e-12);
  EXPECT_NEAR(peek_root_lower(coin, starts, false), 0.95 * (0.7 - 0.3), 1e-12);  // all guess 1
  // Nine faces seen: more branches than the grouping's partitions, the rest sorted.
  const PeekModel die{9};
  starts.assign(18, PeekModel::State{});
  for (std::size_t i = 0; i < starts.size(); ++i)
    starts[i].face = static_cast<std::uint8_t>((i * 5) % 9);
  EXPECT_NEAR(peek_root_lower(die, starts, true), 0.95 * 1.0, 1e-12);
  EXPECT_NEAR(peek_root_lower(die, starts, false), 0.95 * (2.0 - 16.0) / 18.0, 1e-12);
}

TEST(DespotSolver, StopsCleanlyWhenAPoolRunsOut) {
  Tag tag;
  SolverConfig config;
  config.scenarios = 100;
  config.max_vnodes = 300;
  config.max_qnodes = 300;
  config.max_tree_particles = 2'000;
  auto solver = std::make_unique<Solver<Tag>>();
  ASSERT_TRUE(solver->init(tag, config));
  const auto starts = start_states(tag, 100, 2);
  SearchLimits limits;
  limits.max_trials = 10'000;
  SearchStats stats;
  const hal::alloc::Scope scope;
  const ValuedAction action = solver->search(starts, 2, limits, stats);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(stats.pool_exhausted);
  EXPECT_LT(stats.trials, 10'000u);
  EXPECT_LE(stats.vnodes, 300u);
  EXPECT_GE(action.action, 0);
  EXPECT_LT(action.action, tag.num_actions());
  EXPECT_TRUE(solver->bounds_consistent());
  // And where the particles go into the pool at expansion (RockSample: no rollouts to keep).
  auto rs = RockSample::make(7, 8);
  ASSERT_TRUE(rs);
  config.max_vnodes = config.max_qnodes = 100'000;
  auto rs_solver = std::make_unique<Solver<RockSample>>();
  ASSERT_TRUE(rs_solver->init(rs.value(), config));
  const auto rs_starts = start_states(rs.value(), 100, 2);
  const hal::alloc::Scope rs_scope;
  const ValuedAction rs_action = rs_solver->search(rs_starts, 2, limits, stats);
  EXPECT_EQ(rs_scope.allocations(), 0u);
  EXPECT_TRUE(stats.pool_exhausted);
  EXPECT_LE(stats.tree_particles, 2'000u);
  EXPECT_LT(rs_action.action, rs.value().num_actions());
  EXPECT_TRUE(rs_solver->bounds_consistent());
}

// A clock that moves 1 ms each time it is read: a search with a deadline 40 readings away must
// stop by itself, whatever the machine's speed.
class SteppingClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const override { return now_ += hal::kNsPerMs; }

 private:
  mutable hal::TimeNs now_ = 0;
};

TEST(DespotSolver, StopsAtItsDeadline) {
  Tag tag;
  SolverConfig config;
  config.scenarios = 50;
  auto solver = std::make_unique<Solver<Tag>>();
  ASSERT_TRUE(solver->init(tag, config));
  const auto starts = start_states(tag, 50, 3);
  SteppingClock clock;
  SearchLimits limits;
  limits.clock = &clock;
  limits.deadline_ns = clock.now_ns() + 40 * hal::kNsPerMs;
  SearchStats stats;
  (void)solver->search(starts, 3, limits, stats);
  EXPECT_TRUE(stats.deadline_reached);
  EXPECT_LT(clock.now_ns(), limits.deadline_ns + 5 * hal::kNsPerMs);
}

// One Tag episode from `seed`: on_start(truth) once, then choose(t) for each action and
// observe(action, obs) after each step that did not end the episode. Returns the discounted return.
template <typename Start, typename Choose, typename Observe>
double play_tag(const Tag& tag, std::uint64_t seed, Start&& on_start, Choose&& choose,
                Observe&& observe) {
  hal::Random world(seed);
  StepRandom start(world.next_u64());
  Tag::State truth = tag.sample_initial(start);
  on_start(truth);
  double total = 0.0, discount = 1.0;
  for (int t = 0; t < 60; ++t) {
    const int action = choose(t);
    StepRandom r(world.next_u64());
    double reward = 0.0;
    Observation obs = 0;
    const bool done = tag.step(truth, r, action, reward, obs);
    total += discount * reward;
    discount *= tag.discount();
    if (done) break;
    observe(action, obs);
  }
  return total;
}

// Episodes of Tag with a fixed trial budget: better than acting at random, and without the heap.
TEST(DespotSolver, PlaysTagBetterThanChanceWithoutTheHeap) {
  Tag tag;
  const SolverConfig config = small_tag_config();
  auto solver = std::make_unique<Solver<Tag>>();
  ASSERT_TRUE(solver->init(tag, config));
  ParticleBelief<Tag> belief;
  ASSERT_TRUE(belief.init(tag, 500));
  std::vector<Tag::State> starts(50), initial(500);
  double despot_total = 0.0, random_total = 0.0;
  constexpr int kEpisodes = 5;
  std::uint64_t allocations = 0;
  for (std::uint64_t e = 1; e <= kEpisodes; ++e) {
    hal::Random actions(e * 17);
    random_total += play_tag(
        tag, e, [](const Tag::State&) {},
        [&](int) { return static_cast<int>(actions.below(Tag::kActionCount)); },
        [](int, Observation) {});
    // The same episode seed, played by DESPOT on its belief.
    hal::Random planner(e * 31);
    const hal::alloc::Scope scope;
    despot_total += play_tag(
        tag, e,
        [&](const Tag::State& truth) {
          for (auto& s : initial) {
            StepRandom r(planner.next_u64());
            s = tag.initial_belief_particle(truth, r);
          }
          belief.assign(initial);
        },
        [&](int) {
          belief.sample(starts, planner);
          SearchLimits limits;
          limits.max_trials = 15;
          SearchStats stats;
          return solver->search(starts, planner.next_u64(), limits, stats).action;
        },
        [&](int action, Observation obs) { (void)belief.update(action, obs, planner); });
    allocations += scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(despot_total / kEpisodes, random_total / kEpisodes + 5.0);
}

}  // namespace
}  // namespace socnav::planner::despot
