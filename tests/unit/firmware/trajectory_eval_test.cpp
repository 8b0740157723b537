#include "socnav/sim/trajectory_eval.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string_view>

namespace socnav::firmware {
namespace {

// Real pedestrians (UCY zara01, 40 s) walking past a standing lidar: the laser path tracks the
// people the lidar can see, with and without clutter. Seeded: the figures repeat exactly.
TEST(TrajectoryEval, TracksRealPedestriansTheLidarSees) {
  auto points =
      load_trajectories(SOCNAV_SOURCE_DIR "/tests/data/trajectories/zara01_first40s.txt", 0.04);
  ASSERT_TRUE(points) << points.error().message.c_str();
  TrajectoryEvalOptions options;
  options.duration_s = 40.0;
  EXPECT_EQ(options.birth_min_free_beams, 7u);  // the loop's: Leigh et al.'s free-space test
  const TrajectoryEvalResult clean = evaluate_laser_path(points.value(), options);
  EXPECT_GT(clean.people, 10u);
  EXPECT_GT(clean.visible, 300u);
  EXPECT_GT(clean.visible_recall(), 0.7);
  // The test's cost: people already in the scene when the replay starts wait for a track until
  // they walk into space the lidar saw through. Born anywhere, more of them are held.
  TrajectoryEvalOptions anywhere = options;
  anywhere.birth_min_free_beams = 0;
  EXPECT_GT(evaluate_laser_path(points.value(), anywhere).visible_recall(),
            clean.visible_recall() + 0.02);
  EXPECT_GT(clean.counts.mota(), 0.2);
  EXPECT_LT(clean.counts.motp_m(), 0.2);
  options.clutter = 0.20;
  const TrajectoryEvalResult cluttered = evaluate_laser_path(points.value(), options);
  EXPECT_GT(cluttered.visible_recall(), 0.6);
  EXPECT_LE(cluttered.counts.mota(), clean.counts.mota());
  const TrajectoryEvalResult again = evaluate_laser_path(points.value(), options);
  EXPECT_EQ(again.counts.false_positives, cluttered.counts.false_positives);
  EXPECT_EQ(again.counts.matches, cluttered.counts.matches);
}

TEST(TrajectoryEval, ABrokenFileIsAnError) {
  EXPECT_FALSE(load_trajectories("/nonexistent/trajectories.txt", 0.04));
  const char* bad = "/tmp/socnav_bad_trajectories.txt";
  std::FILE* f = std::fopen(bad, "w");
  ASSERT_NE(f, nullptr);
  std::fputs("0 1 2.0 3.0\nten 1 2 3\n", f);
  std::fclose(f);
  const auto loaded = load_trajectories(bad, 0.04);
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().message.view().find(":2:"), std::string_view::npos);
}

}  // namespace
}  // namespace socnav::firmware

namespace socnav::firmware {
namespace {

TEST(TrajectoryEval, ReadsTheObsmatLayout) {
  const char* path = "/tmp/socnav_obsmat.txt";
  std::FILE* f = std::fopen(path, "w");
  ASSERT_NE(f, nullptr);
  std::fputs(
      "   7.8e+02   1.0e+00   8.4568443e+00   0.0e+00   3.5880664e+00   1.67e+00   0.0e+00   "
      "1.76e-01\n"
      "   7.86e+02  1.0e+00   9.1255301e+00   0.0e+00   3.6585832e+00   1.66e+00   0.0e+00   "
      "3.27e-01\n",
      f);
  std::fclose(f);
  const auto loaded = load_trajectories(path, 1.0 / 15.0, TrajectoryLayout::kObsmat);
  ASSERT_TRUE(loaded) << loaded.error().message.c_str();
  ASSERT_EQ(loaded.value().size(), 2u);
  EXPECT_DOUBLE_EQ(loaded.value()[1].y_m, 3.6585832);  // the fifth column, not the (zero) z
  EXPECT_NEAR(loaded.value()[1].time_s - loaded.value()[0].time_s, 0.4, 1e-9);
  // Read without the obsmat layout, the same rows would give z for y: refused, with the hint.
  const auto as_xy = load_trajectories(path, 1.0 / 15.0);
  ASSERT_FALSE(as_xy);
  EXPECT_NE(as_xy.error().message.view().find("give --obsmat"), std::string_view::npos)
      << as_xy.error().message.c_str();
  // And four columns are not an obsmat file.
  const auto as_obsmat =
      load_trajectories(SOCNAV_SOURCE_DIR "/tests/data/trajectories/zara01_first40s.txt", 0.04,
                        TrajectoryLayout::kObsmat);
  ASSERT_FALSE(as_obsmat);
  EXPECT_NE(as_obsmat.error().message.view().find("4 columns, not the 8"), std::string_view::npos)
      << as_obsmat.error().message.c_str();
}

// The replay ends with the file: past its last row nobody is annotated, and simulating on would
// only add false positives. By default the whole file is replayed.
TEST(TrajectoryEval, ReplaysTheWholeFileAndNoFurther) {
  auto points =
      load_trajectories(SOCNAV_SOURCE_DIR "/tests/data/trajectories/zara01_first40s.txt", 0.04);
  ASSERT_TRUE(points) << points.error().message.c_str();
  TrajectoryEvalOptions whole;
  EXPECT_EQ(whole.duration_s, 0.0);
  TrajectoryEvalOptions longer;
  longer.duration_s = 1000.0;
  const TrajectoryEvalResult a = evaluate_laser_path(points.value(), whole);
  const TrajectoryEvalResult b = evaluate_laser_path(points.value(), longer);
  EXPECT_EQ(a.counts.frames, b.counts.frames);
  EXPECT_EQ(a.counts.false_positives, b.counts.false_positives);
  const double span = points.value().back().time_s - points.value().front().time_s;
  EXPECT_LE(static_cast<double>(a.counts.frames), span / whole.cycle_s + 2.0);
}

}  // namespace
}  // namespace socnav::firmware
