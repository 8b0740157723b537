#include "socnav/perception/clear_mot.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace socnav::perception {
namespace {

// Three frames, hand-scored:
//  1: truth A (0,0), B (5,0); hypotheses 1 at (0.1,0) and 2 at (5,0.2): two matches.
//  2: A, B; hypothesis 2 now beside A and 1 beside B: both pairs change, two id switches.
//  3: A only; hypotheses 2 at A, 3 at (9,9): a match and a false positive; B is not in this
//     frame (not a miss). And a truth C with nothing near it: a miss.
TEST(ClearMot, CountsMatchesMissesFalsePositivesAndSwitches) {
  ClearMot mot(0.75);
  const std::vector<MotObject> t1 = {{1, 0, 0}, {2, 5, 0}}, h1 = {{1, 0.1, 0}, {2, 5, 0.2}};
  mot.frame(t1, h1);
  const std::vector<MotObject> h2 = {{2, 0.0, 0.3}, {1, 5.0, 0.0}};
  mot.frame(t1, h2);
  const std::vector<MotObject> t3 = {{1, 0, 0}, {3, -4, -4}}, h3 = {{2, 0.2, 0.0}, {3, 9, 9}};
  mot.frame(t3, h3);
  const MotCounts& c = mot.counts();
  EXPECT_EQ(c.frames, 3u);
  EXPECT_EQ(c.ground_truth, 6u);
  EXPECT_EQ(c.matches, 5u);
  EXPECT_EQ(c.misses, 1u);
  EXPECT_EQ(c.false_positives, 1u);
  EXPECT_EQ(c.id_switches, 2u);
  EXPECT_NEAR(c.mota(), 1.0 - 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(c.motp_m(), (0.1 + 0.2 + 0.3 + 0.0 + 0.2) / 5.0, 1e-12);
}

// A correspondence within the threshold is kept even when another hypothesis comes nearer.
TEST(ClearMot, KeepsAValidCorrespondence) {
  ClearMot mot(0.75);
  const std::vector<MotObject> truth = {{7, 0, 0}};
  mot.frame(truth, std::vector<MotObject>{{1, 0.5, 0}});
  mot.frame(truth, std::vector<MotObject>{{1, 0.6, 0}, {2, 0.05, 0}});
  EXPECT_EQ(mot.counts().id_switches, 0u);
  EXPECT_EQ(mot.counts().false_positives, 1u);
  EXPECT_EQ(mot.counts().matches, 2u);
}

}  // namespace
}  // namespace socnav::perception
