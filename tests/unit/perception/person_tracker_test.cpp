#include "socnav/perception/person_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/random.hpp"

namespace socnav::perception {
namespace {

// Against every assignment of 5 rows to 6 columns, by enumeration.
TEST(Assignment, FindsTheMinimumCostPairing) {
  hal::Random rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    double cost[5][6];
    for (auto& row : cost) {
      for (double& c : row) c = rng.uniform() * 10.0;
    }
    Assignment<8> solver;
    std::array<int, 8> row_to_col{};
    const double total = solver.solve(
        5, 6, [&](int r, int c) { return cost[r][c]; }, 1e9, row_to_col);
    std::vector<int> cols = {0, 1, 2, 3, 4, 5};
    double best = 1e18;
    do {
      double sum = 0.0;
      for (int r = 0; r < 5; ++r) sum += cost[r][cols[r]];
      best = std::min(best, sum);
    } while (std::next_permutation(cols.begin(), cols.end()));
    EXPECT_NEAR(total, best, 1e-9);
    // The transpose (6 rows, 5 columns) gives the same pairs.
    std::array<int, 8> col_to_row{};
    EXPECT_NEAR(solver.solve(
                    6, 5, [&](int r, int c) { return cost[c][r]; }, 1e9, col_to_row),
                best, 1e-9);
    for (int r = 0; r < 5; ++r) EXPECT_EQ(col_to_row[static_cast<std::size_t>(row_to_col[r])], r);
  }
}

TEST(Assignment, LeavesGatedPairsUnassigned) {
  Assignment<4> solver;
  std::array<int, 4> row_to_col{};
  const double cost[2][2] = {{1.0, 1e9}, {1e9, 1e9}};
  EXPECT_DOUBLE_EQ(solver.solve(
                       2, 2, [&](int r, int c) { return cost[r][c]; }, 1e9, row_to_col),
                   1.0);
  EXPECT_EQ(row_to_col[0], 0);
  EXPECT_EQ(row_to_col[1], Assignment<4>::kUnassigned);
}

constexpr hal::TimeNs kScanNs = 100 * hal::kNsPerMs;

TEST(PersonTracker, ConfirmsAWalkerAndEstimatesItsVelocity) {
  PersonTracker tracker;
  hal::Random rng(1);
  for (int k = 0; k < 30; ++k) {
    const double t = k * 0.1;
    const Detection d{1.0 + 1.2 * t + 0.05 * rng.normal(), 2.0 - 0.4 * t + 0.05 * rng.normal(),
                      1.0};
    tracker.step(k * kScanNs, &d, 1);
    if (k == 1) {
      EXPECT_FALSE(tracker.tracks()[0].confirmed);
    }
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const Track& t = tracker.tracks()[0];
  EXPECT_TRUE(t.confirmed);
  EXPECT_EQ(t.id, 1u);
  EXPECT_NEAR(t.state(2), 1.2, 0.2);
  EXPECT_NEAR(t.state(3), -0.4, 0.2);
}

// Two people walk through each other's path; each keeps its id.
TEST(PersonTracker, FollowsTwoCrossingPeopleWithoutSwappingIds) {
  PersonTracker tracker;
  hal::Random rng(5);
  std::uint32_t id_a = 0, id_b = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = k * 0.1;
    const Detection d[2] = {
        {0.0 + 1.0 * t + 0.03 * rng.normal(), 0.0 + 0.5 * t + 0.03 * rng.normal(), 1.0},
        {0.0 + 1.0 * t + 0.03 * rng.normal(), 3.0 - 0.5 * t + 0.03 * rng.normal(), 1.0}};
    tracker.step(k * kScanNs, d, 2);
    ASSERT_EQ(tracker.tracks().size(), 2u) << "scan " << k;
    for (const Track& tr : tracker.tracks()) {
      const bool is_a =
          std::fabs(tr.state(1) - (0.0 + 0.5 * t)) < std::fabs(tr.state(1) - (3.0 - 0.5 * t));
      if (k == 5) (is_a ? id_a : id_b) = tr.id;
      if (k > 5 && std::fabs(t - 3.0) > 0.35) {  // away from the crossing itself, ids must match
        EXPECT_EQ(tr.id, is_a ? id_a : id_b) << "scan " << k;
      }
    }
  }
  EXPECT_NE(id_a, id_b);
}

TEST(PersonTracker, DropsAPersonNoLongerSeenAndNeverReusesAnId) {
  PersonTracker tracker;
  const Detection d{1.0, 1.0, 1.0};
  for (int k = 0; k < 5; ++k) tracker.step(k * kScanNs, &d, 1);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  for (int k = 5; k < 17; ++k) tracker.step(k * kScanNs, nullptr, 0);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.step(17 * kScanNs, &d, 1);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 2u);
  // A one-off false detection starts a tentative track that dies at its first miss.
  const Detection ghost{5.0, 5.0, 1.0};
  const Detection both[2] = {d, ghost};
  tracker.step(18 * kScanNs, both, 2);
  EXPECT_EQ(tracker.tracks().size(), 2u);
  tracker.step(19 * kScanNs, &d, 1);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  // A weak detection (one blob, not two legs) starts nothing.
  const Detection blob{-3.0, 2.0, 0.5};
  const Detection with_blob[2] = {d, blob};
  tracker.step(20 * kScanNs, with_blob, 2);
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

TEST(PersonTracker, ThirtyTwoPeopleWithoutTheHeapAndOverflowCounted) {
  PersonTracker tracker;
  std::array<Detection, 70> crowd{};
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    crowd[i] = {static_cast<double>(i % 8) * 1.5, static_cast<double>(i / 8) * 1.5, 1.0};
  }
  const hal::alloc::Scope scope;
  for (int k = 0; k < 50; ++k) tracker.step(k * kScanNs, crowd.data(), 32);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(tracker.tracks().size(), 32u);
  tracker.step(50 * kScanNs, crowd.data(), crowd.size());  // more than it can take
  EXPECT_EQ(tracker.dropped_detections(), crowd.size() - PersonTracker::kMaxDetections);
  EXPECT_GT(tracker.births_refused(), 0u);
  EXPECT_EQ(tracker.tracks().size(), PersonTracker::kMaxTracks);
}

// Leigh et al.'s test: a chair leg seen scan after scan is never a person, a walker is once they
// have gone confirm_travel_m.
TEST(PersonTracker, WithATravelTestConfirmsOnlyWhatHasMoved) {
  TrackerConfig config;
  config.confirm_travel_m = 0.5;
  PersonTracker tracker(config);
  hal::Random rng(2);
  int walker_confirmed_at = -1;
  for (int k = 0; k < 40; ++k) {
    const double t = k * 0.1;
    const Detection d[2] = {{3.0 + 0.03 * rng.normal(), 1.0 + 0.03 * rng.normal(), 1.0},
                            {0.0 + 1.0 * t + 0.03 * rng.normal(), -1.0 + 0.03 * rng.normal(), 1.0}};
    tracker.step(k * kScanNs, d, 2);
    for (const Track& track : tracker.tracks()) {
      if (track.state(0) > 2.5 && track.state(1) > 0.0) {
        EXPECT_FALSE(track.confirmed) << "the still object, scan " << k;
      } else if (track.confirmed && walker_confirmed_at < 0) {
        walker_confirmed_at = k;
        EXPECT_GE(track.travelled_m, 0.5);
      }
    }
  }
  // About half a metre at 1 m/s, and the filter's lag behind it.
  EXPECT_GE(walker_confirmed_at, 5);
  EXPECT_LE(walker_confirmed_at, 12);
  ASSERT_EQ(tracker.tracks().size(), 2u);
}

TEST(PersonTracker, KeepsATentativeTrackThroughMissesShorterThanItsTimeout) {
  TrackerConfig config;
  config.confirm_hits = 4;
  config.tentative_delete_after_s = 0.25;
  PersonTracker tracker(config);
  const Detection d{2.0, 0.0, 1.0};
  tracker.step(0, &d, 1);
  tracker.step(kScanNs, &d, 1);
  tracker.step(2 * kScanNs, nullptr, 0);  // 0.1 s unseen: kept
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  tracker.step(3 * kScanNs, nullptr, 0);  // 0.2 s
  ASSERT_EQ(tracker.tracks().size(), 1u);
  tracker.step(4 * kScanNs, &d, 1);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const std::uint32_t id = tracker.tracks()[0].id;
  tracker.step(5 * kScanNs, &d, 1);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  // Without the timeout a tentative track goes at its first miss.
  PersonTracker strict;
  strict.step(0, &d, 1);
  strict.step(kScanNs, nullptr, 0);
  EXPECT_TRUE(strict.tracks().empty());
}

}  // namespace
}  // namespace socnav::perception
