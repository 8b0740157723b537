#include "socnav/planner/despot/laser_tag.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace socnav::planner::despot {
namespace {

LaserTag::State at(const LaserTag& m, int rx, int ry, int ox, int oy) {
  return {static_cast<std::uint8_t>(m.floor().cell_at(rx, ry)),
          static_cast<std::uint8_t>(m.floor().cell_at(ox, oy))};
}

TEST(LaserTagModel, HasSevenByElevenCellsWithEightConnectedObstacles) {
  const LaserTag m;
  EXPECT_EQ(m.floor().width(), 11);
  EXPECT_EQ(m.floor().height(), 7);
  EXPECT_EQ(m.floor().cell_count(), 11 * 7 - 8);
  for (int c = 1; c < m.floor().cell_count(); ++c) EXPECT_LT(m.floor().distance(0, c), 0xFF);
  // The fixed seed fixes the map: these cells of the seeded layout are obstacles.
  //   y 6  ...........
  //     5  #.......#..
  //     4  ...........
  //     3  .#........#
  //     2  ...##..#...
  //     1  ...........
  //     0  ........#..
  const char* rows[] = {"........#..", "...........", "...##..#...", ".#........#",
                        "...........", "#.......#..", "..........."};
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 11; ++x) EXPECT_EQ(m.blocked(x, y), rows[y][x] == '#') << x << "," << y;
  }
}

TEST(LaserTagModel, BeamsStopAtWallsObstaclesAndTheOpponent) {
  const LaserTag m;
  // Robot at (0, 0), the opponent off every beam at (10, 4).
  const LaserTag::State s = at(m, 0, 0, 10, 4);
  EXPECT_EQ(m.range_steps(s, 0), 5);  // N: the obstacle at (0, 5)
  EXPECT_EQ(m.range_steps(s, 1), 1);  // S: the wall at once
  EXPECT_EQ(m.range_steps(s, 2), 8);  // E: the obstacle at (8, 0)
  EXPECT_EQ(m.range_steps(s, 3), 1);  // W: the wall
  EXPECT_EQ(m.range_steps(s, 4), 7);  // NE: (1, 1) to (6, 6) free, then the wall
  // The opponent on the east beam, three cells away, blocks it.
  EXPECT_EQ(m.range_steps(at(m, 0, 0, 3, 0), 2), 3);
  // ... and on the NE diagonal two cells away.
  EXPECT_EQ(m.range_steps(at(m, 0, 0, 2, 2), 4), 2);
}

TEST(LaserTagModel, ReadingsAreAFoldedNormalThatNeverExceedsTheRange) {
  const LaserTag m;
  for (int beam : {0, 4}) {
    for (int steps = 1; steps <= 11; ++steps) {
      const double range = steps * (LaserTag::is_diagonal(beam) ? std::sqrt(2.0) : 1.0);
      double total = 0.0;
      for (int r = 0; r < LaserTag::kMaxReadings; ++r) {
        const double p = m.reading_probability(beam, steps, r);
        if (r >= range) {
          EXPECT_EQ(p, 0.0) << "beam " << beam << " steps " << steps << " r " << r;
        }
        total += p;
      }
      EXPECT_NEAR(total, 1.0, 1e-12);
    }
  }
  // A beam of one cell always reads 0; of 10 cells, the reading 9 (just short) is the likeliest.
  EXPECT_DOUBLE_EQ(m.reading_probability(0, 1, 0), 1.0);
  EXPECT_GT(m.reading_probability(0, 10, 9), m.reading_probability(0, 10, 5));
  // Hand-computed: P(reading 9 | range 10, sigma 2.5) = 2 (Phi(0) - Phi(-0.4)) = 0.310843.
  EXPECT_NEAR(m.reading_probability(0, 10, 9), 0.310843, 1e-6);
}

TEST(LaserTagModel, SampledObservationsMatchTheirProbability) {
  const LaserTag m;
  const LaserTag::State start = at(m, 5, 3, 9, 0);
  // Moving west from (5, 3); the opponent moves too. The empirical frequency of the east beam's
  // reading, given the state reached, matches the model's probability.
  int hits = 0, trials = 0;
  double expected = 0.0;
  for (std::uint64_t k = 0; k < 20'000; ++k) {
    LaserTag::State s = start;
    StepRandom rng(k);
    double reward = 0.0;
    Observation obs = 0;
    ASSERT_FALSE(m.step(s, rng, LaserTag::kWest, reward, obs));
    EXPECT_EQ(reward, -1.0);
    EXPECT_GT(m.observation_probability(s, LaserTag::kWest, obs), 0.0);
    if (s.opponent != start.opponent) continue;  // keep one state reached for the frequency
    ++trials;
    const int east = m.range_steps(s, 2);
    expected = m.reading_probability(2, east, east - 1);
    if (LaserTag::reading(obs, 2) == east - 1) ++hits;
  }
  ASSERT_GT(trials, 2000);
  EXPECT_NEAR(static_cast<double>(hits) / trials, expected, 0.03);
}

TEST(LaserTagModel, SharingTheOpponentsCellIsSeenAndTaggingEndsTheGame) {
  const LaserTag m;
  LaserTag::State s = at(m, 2, 2, 2, 2);
  EXPECT_EQ(m.observation_probability(s, LaserTag::kNorth, LaserTag::kSameCell), 1.0);
  EXPECT_EQ(m.observation_probability(at(m, 2, 2, 5, 5), LaserTag::kNorth, LaserTag::kSameCell),
            0.0);
  StepRandom rng(1);
  double reward = 0.0;
  Observation obs = 0;
  EXPECT_TRUE(m.step(s, rng, LaserTag::kTag, reward, obs));
  EXPECT_EQ(reward, 10.0);
  LaserTag::State apart = at(m, 0, 0, 10, 6);
  EXPECT_FALSE(m.step(apart, rng, LaserTag::kTag, reward, obs));
  EXPECT_EQ(reward, -10.0);
  // The robot does not know its start: its initial belief spreads over the free cells.
  StepRandom draw(9);
  std::array<int, TagFloor::kMaxCells> seen{};
  for (int i = 0; i < 10'000; ++i) ++seen[m.initial_belief_particle(apart, draw).robot];
  for (int c = 0; c < m.floor().cell_count(); ++c) EXPECT_GT(seen[c], 60) << c;
}

}  // namespace
}  // namespace socnav::planner::despot
