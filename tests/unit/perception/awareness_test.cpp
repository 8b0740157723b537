#include "socnav/perception/awareness.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace socnav::perception {
namespace {

// Ten cycles a second: a person looking at the robot becomes aware after epsilon = 5 s.
TEST(Awareness, EyeContactForEpsilonSecondsMakesAPersonAware) {
  AwarenessIntegrator latched;
  const std::vector<GazeSample> looking = {{7, 1.0}};
  for (int cycle = 0; cycle < 49; ++cycle) latched.update(looking, 0.1);
  EXPECT_EQ(latched.awareness(7), -1);  // 4.9 s
  latched.update(looking, 0.1);
  latched.update(looking, 0.1);
  EXPECT_EQ(latched.awareness(7), 1);  // 5.1 s
  EXPECT_NEAR(latched.integral_s(7), 5.1, 1e-9);
  // Half-hearted glances (p_gaze 0.5) take twice as long.
  AwarenessIntegrator glances;
  const std::vector<GazeSample> half = {{3, 0.5}};
  for (int cycle = 0; cycle < 101; ++cycle) glances.update(half, 0.1);
  EXPECT_EQ(glances.awareness(3), 1);
}

TEST(Awareness, LatchedStaysAwareDecayingForgets) {
  AwarenessConfig decaying;
  decaying.mode = AwarenessMode::kDecaying;
  AwarenessIntegrator latched, decays(decaying);
  const std::vector<GazeSample> looking = {{1, 1.0}}, away = {{1, 0.0}}, unseen = {{1, -1.0}};
  for (int cycle = 0; cycle < 60; ++cycle) {
    latched.update(looking, 0.1);
    decays.update(looking, 0.1);
  }
  EXPECT_EQ(latched.awareness(1), 1);
  EXPECT_EQ(decays.awareness(1), 1);
  // Out of the camera's view: nothing changes.
  for (int cycle = 0; cycle < 30; ++cycle) decays.update(unseen, 0.1);
  EXPECT_EQ(decays.awareness(1), 1);
  // Looking away for 2 s.
  for (int cycle = 0; cycle < 20; ++cycle) {
    latched.update(away, 0.1);
    decays.update(away, 0.1);
  }
  EXPECT_EQ(latched.awareness(1), 1);
  EXPECT_EQ(decays.awareness(1), -1);
  EXPECT_NEAR(decays.integral_s(1), 4.0, 1e-9);
}

// Track 1 is an aware person's (6 s of eye contact), track 2 an unaware one's. Walking apart they
// keep their own G; once they pass within identity_doubt_m the tracks may have swapped, and each
// keeps only what both had: neither is aware until eye contact makes them so again. Far apart,
// or with the test off, nothing passes between them.
TEST(Awareness, TwoTracksThatPassCloseKeepOnlyTheAwarenessBothHad) {
  const auto walk = [](AwarenessIntegrator& a, double gap_m) {
    for (int cycle = 0; cycle < 60; ++cycle) {
      a.update(std::vector<GazeSample>{{1, 1.0, 0.0, 0.0}, {2, 0.0, 3.0, 0.0}}, 0.1);
    }
    a.update(std::vector<GazeSample>{{1, -1.0, 0.0, 0.0}, {2, -1.0, gap_m, 0.0}}, 0.1);
  };
  AwarenessIntegrator crossed;
  walk(crossed, 0.3);
  EXPECT_EQ(crossed.awareness(1), -1);
  EXPECT_EQ(crossed.awareness(2), -1);
  EXPECT_EQ(crossed.integral_s(1), 0.0);
  EXPECT_EQ(crossed.doubts(), 1u);
  // Looked at again for epsilon, the one who looks is aware again.
  for (int cycle = 0; cycle < 51; ++cycle)
    crossed.update(std::vector<GazeSample>{{1, 1.0, 0.0, 0.0}, {2, 0.0, 3.0, 0.0}}, 0.1);
  EXPECT_EQ(crossed.awareness(1), 1);
  AwarenessIntegrator apart;
  walk(apart, 0.7);
  EXPECT_EQ(apart.awareness(1), 1);
  EXPECT_EQ(apart.awareness(2), -1);
  AwarenessConfig off;
  off.identity_doubt_m = 0.0;
  AwarenessIntegrator trusting(off);
  walk(trusting, 0.3);
  EXPECT_EQ(trusting.awareness(1), 1);
  // Not placed (a tentative track): never doubted.
  AwarenessIntegrator unplaced;
  for (int cycle = 0; cycle < 60; ++cycle) unplaced.update(std::vector<GazeSample>{{1, 1.0}}, 0.1);
  unplaced.update(std::vector<GazeSample>{{1, -1.0}, {2, -1.0}}, 0.1);
  EXPECT_EQ(unplaced.awareness(1), 1);
}

TEST(Awareness, AnEndedTrackIsForgottenAndAnUnknownIdIsNotAware) {
  AwarenessIntegrator a;
  for (int cycle = 0; cycle < 60; ++cycle) a.update(std::vector<GazeSample>{{5, 1.0}}, 0.1);
  EXPECT_EQ(a.awareness(5), 1);
  a.update(std::vector<GazeSample>{{6, 0.0}}, 0.1);  // track 5 ended
  EXPECT_EQ(a.awareness(5), -1);
  EXPECT_EQ(a.awareness(99), -1);
  // More people than it holds: counted, and the extra ones read as not aware.
  std::vector<GazeSample> crowd;
  for (std::uint32_t id = 100; id < 100 + AwarenessIntegrator::kMaxPeople + 3; ++id)
    crowd.push_back({id, 1.0});
  for (int cycle = 0; cycle < 60; ++cycle) a.update(crowd, 0.1);
  EXPECT_GT(a.overflows(), 0u);
  EXPECT_EQ(a.awareness(100), 1);
  EXPECT_EQ(a.awareness(100 + AwarenessIntegrator::kMaxPeople + 2), -1);
}

}  // namespace
}  // namespace socnav::perception
