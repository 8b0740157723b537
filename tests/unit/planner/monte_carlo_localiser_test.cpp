#include "socnav/planner/monte_carlo_localiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "localisation_world.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::planner {
namespace {

using testing::asymmetric_room;
using testing::cast_scan;
using testing::heading_error_rad;
using testing::position_error_m;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(LikelihoodField, ABeamIsLikelyByItsDistanceToTheNearestFaceOfWhatIsNotFree) {
  // A 2 m x 1 m map at 5 cm: one occupied pixel at (0.525, 0.525), unknown right of x = 1.5 m.
  std::vector<std::uint8_t> states(40 * 20, 0);
  states[10 * 40 + 10] = static_cast<std::uint8_t>(PixelState::kOccupied);
  for (std::uint32_t j = 0; j < 20; ++j) {
    for (std::uint32_t i = 30; i < 40; ++i) {
      states[j * 40 + i] = static_cast<std::uint8_t>(PixelState::kUnknown);
    }
  }
  auto map = std::make_unique<ObstacleMap>();
  ASSERT_TRUE(map->assign(40, 20, 0.05, 0.0, 0.0, states));
  auto field = std::make_unique<LikelihoodField>();
  const BeamModel model{0.2, 0.9, 0.1, 20.0, 2.0};
  ASSERT_TRUE(field->build(*map, model));
  // Distances run to the pixel's face, half a pixel short of its centre.
  EXPECT_NEAR(field->distance_m(0.525, 0.525), 0.0, 1e-9);
  EXPECT_NEAR(field->distance_m(1.025, 0.525), 0.475, 0.006);
  EXPECT_NEAR(field->distance_m(0.825, 0.925), 0.475, 0.006);  // 0.3 across, 0.4 up
  // Unknown space bordering free space is a face: inside it, the distance is to its edge.
  EXPECT_NEAR(field->distance_m(1.775, 0.525), 0.225, 0.006);
  EXPECT_NEAR(field->distance_m(1.525, 0.525), 0.0, 1e-9);
  const auto expected = [&](double d) {
    const double hit = std::exp(-0.5 * d * d / 0.04) / (std::sqrt(2.0 * std::acos(-1.0)) * 0.2);
    return std::log(0.9 * hit + 0.1 / 20.0);
  };
  EXPECT_NEAR(field->log_likelihood(1.025, 0.525), expected(0.48), 1e-9);  // stored in whole cm
  EXPECT_NEAR(field->log_likelihood(0.525, 0.525), expected(0.0), 1e-9);
  // Off the map: the farthest distance's, the floor.
  EXPECT_NEAR(field->log_likelihood(-3.0, 0.5), expected(2.0), 1e-9);
  EXPECT_EQ(field->floor_log_likelihood(), field->log_likelihood(50.0, 50.0));
  // A wall three pixels thick: its middle is a pixel from either face, not on the wall.
  std::vector<std::uint8_t> thick(40 * 20, 0);
  for (std::uint32_t j = 0; j < 20; ++j) {
    for (std::uint32_t i = 10; i < 13; ++i) {
      thick[j * 40 + i] = static_cast<std::uint8_t>(PixelState::kOccupied);
    }
  }
  ASSERT_TRUE(map->assign(40, 20, 0.05, 0.0, 0.0, thick));
  ASSERT_TRUE(field->build(*map, model));
  EXPECT_NEAR(field->distance_m(0.575, 0.5), 0.025, 0.006);
  EXPECT_NEAR(field->distance_m(0.525, 0.5), 0.0, 1e-9);
  EXPECT_FALSE(field->build(*map, {0.0, 0.9, 0.1, 20.0, 2.0}));  // no sigma
  EXPECT_FALSE(field->build(*map, {0.2, 0.9, 0.1, 20.0, 3.0}));  // past the stored range
}

TEST(KldSampling, TheBoundGrowsWithTheBinsAndEachBinCountsOnce) {
  EXPECT_EQ(kld_sample_bound(1, 0.05, 2.326), 1.0);
  // k = 1: (1 / 0.1) * (1 - 2/9 + sqrt(2/9) * 2.326)^3.
  const double c = 1.0 - 2.0 / 9.0 + std::sqrt(2.0 / 9.0) * 2.326;
  EXPECT_NEAR(kld_sample_bound(2, 0.05, 2.326), 10.0 * c * c * c, 1e-9);
  double last = 0.0;
  for (std::uint32_t k = 2; k < 2000; k *= 2) {
    const double n = kld_sample_bound(k, 0.05, 2.326);
    EXPECT_GT(n, last);
    last = n;
  }
  // Large k: close to the chi-square mean, (k - 1) / (2 epsilon).
  EXPECT_NEAR(kld_sample_bound(1001, 0.05, 2.326) / (1000 / 0.1), 1.0, 0.12);
  auto bins = std::make_unique<KldBins>();
  bins->clear();
  EXPECT_TRUE(bins->insert(0.1, 0.1, 0.0, 0.5, 0.2));
  EXPECT_FALSE(bins->insert(0.4, 0.2, 0.1, 0.5, 0.2));  // the same bin
  EXPECT_TRUE(bins->insert(0.6, 0.2, 0.1, 0.5, 0.2));
  EXPECT_TRUE(bins->insert(-0.1, 0.2, 0.1, 0.5, 0.2));
  EXPECT_TRUE(bins->insert(0.1, 0.1, -0.1, 0.5, 0.2));
  EXPECT_EQ(bins->occupied(), 4u);
}

// The robot drives circles of 1.3 m radius, 4 cm and 0.03 rad a cycle; its odometry reads 3 %
// long and turns 2 % short, with noise. The lidar sits 10 cm ahead of the base's centre.
struct Drive {
  PlanarPose truth;
  PlanarPose odometry;
  hal::Random noise{3};
  hal::Random scan_noise{4};
  hal::TimeNs now_ns = 0;
  const PlanarPose mount{0.1, 0.0, 0.0};

  void step() {
    const double ds = 0.04, dyaw = 0.03;
    truth = {truth.x_m + ds * std::cos(truth.yaw_rad + 0.5 * dyaw),
             truth.y_m + ds * std::sin(truth.yaw_rad + 0.5 * dyaw),
             wrap_angle(truth.yaw_rad + dyaw)};
    const double ods = ds * 1.03 + 0.002 * noise.normal(),
                 odyaw = dyaw * 0.98 + 0.002 * noise.normal();
    odometry = {odometry.x_m + ods * std::cos(odometry.yaw_rad + 0.5 * odyaw),
                odometry.y_m + ods * std::sin(odometry.yaw_rad + 0.5 * odyaw),
                wrap_angle(odometry.yaw_rad + odyaw)};
    now_ns += hal::ms_to_ns(100);
  }
  // A turn on the spot; the odometry turns 2 % short, with noise.
  void turn(double dyaw) {
    truth.yaw_rad = wrap_angle(truth.yaw_rad + dyaw);
    odometry.yaw_rad = wrap_angle(odometry.yaw_rad + dyaw * 0.98 + 0.002 * noise.normal());
  }
  PlanarPose lidar() const {
    const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
    return {truth.x_m + c * mount.x_m, truth.y_m + s * mount.x_m, truth.yaw_rad};
  }
  // The estimate carried to now by the odometry since the last update.
  static PlanarPose now(const MonteCarloLocaliser& mcl, const PlanarPose& odometry) {
    const PlanarPose& e = mcl.estimate();
    const PlanarPose& o = mcl.estimate_odometry();
    const double dyaw = e.yaw_rad - o.yaw_rad, c = std::cos(dyaw), s = std::sin(dyaw);
    const double dx = odometry.x_m - o.x_m, dy = odometry.y_m - o.y_m;
    return {e.x_m + c * dx - s * dy, e.y_m + s * dx + c * dy, wrap_angle(odometry.yaw_rad + dyaw)};
  }
};

// What a global search did, step by step (Localiser::search).
struct SearchLog {
  int steps = 0;
  bool confirming_seen = false;
  bool trusted_while_searching = false;  // localised before the search ended
};

class Localiser : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = asymmetric_room();
    mcl_ = std::make_unique<MonteCarloLocaliser>();
    ASSERT_TRUE(mcl_->configure(LocaliserConfig{}));
    ASSERT_TRUE(mcl_->set_map(*map_));
    scan_ = std::make_unique<hal::LidarScan>();
  }
  // `cycles` cycles of the drive, each with a new scan; the worst errors over the last `judged`.
  void run(Drive& drive, int cycles, int judged, double& worst_m, double& worst_rad) {
    worst_m = worst_rad = 0.0;
    for (int c = 0; c < cycles; ++c) {
      drive.step();
      cast_scan(*map_, drive.lidar(), 0.01, drive.scan_noise, *scan_);
      mcl_->update(drive.odometry, drive.now_ns, *scan_, true, drive.mount);
      if (c >= cycles - judged) {
        const PlanarPose estimate = Drive::now(*mcl_, drive.odometry);
        worst_m = std::max(worst_m, position_error_m(estimate, drive.truth));
        worst_rad = std::max(worst_rad, heading_error_rad(estimate, drive.truth));
      }
    }
  }
  // One 0.1 s step of a search: a turn of 0.04 rad on the spot if `turn` and the search asks
  // for it, then a new scan.
  void step_search(Drive& drive, bool turn) {
    if (turn && mcl_->wants_turn()) drive.turn(0.04);
    drive.now_ns += hal::ms_to_ns(100);
    cast_scan(*map_, drive.lidar(), 0.01, drive.scan_noise, *scan_);
    mcl_->update(drive.odometry, drive.now_ns, *scan_, true, drive.mount);
  }
  // A robot standing at (3.0, 2.5, 0.7) and a global search begun, the draws seeded `seed`.
  Drive start_search(std::uint64_t seed) {
    Drive drive;
    drive.truth = {3.0, 2.5, 0.7};
    mcl_->reseed(seed);
    mcl_->spread(drive.odometry, drive.now_ns);
    return drive;
  }
  // Up to `steps` steps, until the search has ended.
  SearchLog search(Drive& drive, int steps, bool turn) {
    SearchLog log;
    for (; log.steps < steps && mcl_->search() != GlobalSearch::kNone; ++log.steps) {
      step_search(drive, turn);
      log.confirming_seen = log.confirming_seen || mcl_->search() == GlobalSearch::kConfirming;
      log.trusted_while_searching =
          log.trusted_while_searching ||
          (mcl_->search() != GlobalSearch::kNone && mcl_->health() == LocaliserHealth::kLocalised);
    }
    return log;
  }
  std::unique_ptr<ObstacleMap> map_;
  std::unique_ptr<MonteCarloLocaliser> mcl_;
  std::unique_ptr<hal::LidarScan> scan_;
};

TEST_F(Localiser, ConvergesFromAKnownOffsetAndStaysWithinTenCentimetres) {
  Drive drive;
  drive.truth = {2.5, 2.0, 0.0};
  mcl_->reseed(11);
  mcl_->set_pose({2.8, 1.75, 0.15}, 0.3, 0.15, drive.odometry);  // 39 cm and 8.6 degrees off
  double worst_m = 0, worst_rad = 0;
  run(drive, 300, 250, worst_m, worst_rad);
  EXPECT_LT(worst_m, 0.10);
  EXPECT_LT(worst_rad, 3.0 * kDeg);
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLocalised);
  EXPECT_GE(mcl_->particle_count(), mcl_->config().min_particles);
  EXPECT_LT(mcl_->particle_count(), mcl_->config().max_particles);  // KLD took fewer
  // The raw odometry, for comparison, is off by far more.
  EXPECT_GT(position_error_m(drive.odometry, drive.truth), 0.3);
}

TEST_F(Localiser, FindsItselfAgainAfterAKidnapping) {
  Drive drive;
  drive.truth = {2.5, 2.0, 0.0};
  mcl_->reseed(12);
  mcl_->set_pose(drive.truth, 0.1, 0.05, drive.odometry);
  double worst_m = 0, worst_rad = 0;
  run(drive, 100, 50, worst_m, worst_rad);
  ASSERT_LT(worst_m, 0.10);
  drive.truth = {8.0, 2.5, 1.0};  // carried off; the odometry saw nothing
  bool noticed = false;
  int cycles = 0;
  for (; cycles < 1200; ++cycles) {
    run(drive, 1, 1, worst_m, worst_rad);
    noticed = noticed || mcl_->health() != LocaliserHealth::kLocalised;
    if (noticed && mcl_->health() == LocaliserHealth::kLocalised && worst_m < 0.1) break;
  }
  EXPECT_TRUE(noticed);
  EXPECT_LT(cycles, 1200);
  EXPECT_GT(mcl_->random_particles(), 0u);
  run(drive, 50, 50, worst_m, worst_rad);
  EXPECT_LT(worst_m, 0.10);
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLocalised);
}

// The base gives way as an omnidirectional base does: steps of 10 cm straight to its left and
// back, facing the same way throughout, its odometry 3 % long. Returns the updates that were not
// localised; `worst_m` is the largest error. The omnidirectional model stays localised and
// close; the differential model, to which each step is two quarter turns, spreads the cloud by
// decimetres at a step, and in this room, whose walls pull it back, strays 18 cm.
int side_step_updates_not_localised(MonteCarloLocaliser& mcl, const ObstacleMap& map,
                                    hal::LidarScan& scan, double& worst_m) {
  Drive drive;
  drive.truth = {2.5, 2.0, 0.3};
  mcl.reseed(21);
  mcl.set_pose(drive.truth, 0.02, 0.01, drive.odometry);
  int not_localised = 0;
  worst_m = 0.0;
  for (int c = 0; c < 160; ++c) {
    const double side = (c / 10) % 2 == 0 ? 0.1 : -0.1;  // ten steps left, ten back
    const double left = drive.truth.yaw_rad + 0.5 * std::numbers::pi;
    drive.truth.x_m += side * std::cos(left);
    drive.truth.y_m += side * std::sin(left);
    const double odometry_left = drive.odometry.yaw_rad + 0.5 * std::numbers::pi;
    drive.odometry.x_m += 1.03 * side * std::cos(odometry_left);
    drive.odometry.y_m += 1.03 * side * std::sin(odometry_left);
    drive.now_ns += hal::ms_to_ns(100);
    cast_scan(map, drive.lidar(), 0.01, drive.scan_noise, scan);
    if (!mcl.update(drive.odometry, drive.now_ns, scan, true, drive.mount)) continue;
    if (mcl.health() != LocaliserHealth::kLocalised) ++not_localised;
    worst_m = std::max(worst_m, position_error_m(Drive::now(mcl, drive.odometry), drive.truth));
  }
  return not_localised;
}

TEST_F(Localiser, AnOmnidirectionalBaseStaysLocalisedSteppingSideways) {
  LocaliserConfig c;
  c.motion = {0.05, 0.05, 0.05, 0.05, 0.05};  // the firmware's
  ASSERT_TRUE(mcl_->configure(c));
  double omni_worst_m = 0.0;
  EXPECT_EQ(side_step_updates_not_localised(*mcl_, *map_, *scan_, omni_worst_m), 0);
  EXPECT_LT(omni_worst_m, 0.06);
  c.drive = DriveModel::kDifferential;
  ASSERT_TRUE(mcl_->configure(c));
  double differential_worst_m = 0.0;
  (void)side_step_updates_not_localised(*mcl_, *map_, *scan_, differential_worst_m);
  EXPECT_GT(differential_worst_m, 0.12);  // 18 cm here, against under 4
}

TEST_F(Localiser, GlobalLocalisationTrustsAPlaceOnlyAfterATurnOnTheSpot) {
  Drive drive = start_search(13);
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLost);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kSearching);
  const SearchLog log = search(drive, 1500, true);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kNone);
  EXPECT_TRUE(log.confirming_seen);
  EXPECT_FALSE(log.trusted_while_searching);
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLocalised);
  EXPECT_EQ(mcl_->confirmed_searches(), 1u);
  EXPECT_LT(position_error_m(Drive::now(*mcl_, drive.odometry), drive.truth), 0.15);
  EXPECT_LT(heading_error_rad(Drive::now(*mcl_, drive.odometry), drive.truth), 3.0 * kDeg);
  // A full turn at 0.4 rad/s is 157 steps: the place was found before it.
  EXPECT_GT(log.steps, 157);
  // Localised, it no longer updates standing still.
  const std::uint64_t before = mcl_->updates();
  drive.now_ns += hal::ms_to_ns(5000);
  EXPECT_FALSE(mcl_->update(drive.odometry, drive.now_ns, *scan_, true, drive.mount));
  EXPECT_EQ(mcl_->updates(), before);
  RecordProperty("steps", log.steps);
}

TEST_F(Localiser, AStandingSearchFindsACandidateButNeverTrustsIt) {
  Drive drive = start_search(13);
  const SearchLog log = search(drive, 600, false);
  EXPECT_TRUE(log.confirming_seen);
  EXPECT_FALSE(log.trusted_while_searching);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kConfirming);
  EXPECT_TRUE(mcl_->wants_turn());
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLost);
}

TEST_F(Localiser, ACandidateTheTurnDisprovesIsDroppedAndTheRightPlaceFound) {
  Drive drive = start_search(14);
  int steps = 0;
  for (; steps < 1500 && mcl_->search() != GlobalSearch::kConfirming; ++steps) {
    step_search(drive, true);
  }
  ASSERT_EQ(mcl_->search(), GlobalSearch::kConfirming);
  drive.truth = {8.0, 2.5, 1.0};  // carried off mid-turn; the odometry saw nothing
  const SearchLog log = search(drive, 1500, true);
  EXPECT_GE(mcl_->rejected_candidates(), 1u);
  EXPECT_FALSE(log.trusted_while_searching);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kNone);
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLocalised);
  EXPECT_LT(position_error_m(Drive::now(*mcl_, drive.odometry), drive.truth), 0.15);
}

TEST_F(Localiser, ASearchGivesUpAtItsTimeoutAndTheRobotStaysLost) {
  LocaliserConfig c;
  c.search_timeout_s = 5.0;
  ASSERT_TRUE(mcl_->configure(c));
  Drive drive = start_search(13);
  (void)search(drive, 49, false);
  EXPECT_TRUE(mcl_->wants_turn());
  (void)search(drive, 20, false);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kFailed);
  EXPECT_FALSE(mcl_->wants_turn());
  EXPECT_EQ(mcl_->health(), LocaliserHealth::kLost);
  // A set pose ends it.
  mcl_->set_pose(drive.truth, 0.1, 0.05, drive.odometry);
  EXPECT_EQ(mcl_->search(), GlobalSearch::kNone);
}

TEST_F(Localiser, ABeamThroughAWallIsToldFromOneThatEndsAtIt) {
  // The room's half wall runs x 4.2-4.3 m, y 0.1-5.2 m.
  EXPECT_TRUE(mcl_->through_wall(3.0, 2.0, 6.0, 2.0));   // across it
  EXPECT_TRUE(mcl_->through_wall(6.0, 4.0, 2.0, 3.0));   // across it the other way, slanted
  EXPECT_FALSE(mcl_->through_wall(3.0, 2.0, 4.2, 2.0));  // ending on its face
  EXPECT_FALSE(mcl_->through_wall(3.0, 2.0, 3.0, 7.0));  // beside it
  EXPECT_FALSE(mcl_->through_wall(3.0, 6.0, 6.0, 6.0));  // past its open end
  // Along its face, a centimetre into it, ending in it: no crossing.
  EXPECT_FALSE(mcl_->through_wall(4.21, 5.5, 4.21, 1.0));
}

TEST_F(Localiser, UpdatesTouchNoHeap) {
  Drive drive;
  drive.truth = {2.5, 2.0, 0.0};
  mcl_->set_pose(drive.truth, 0.2, 0.1, drive.odometry);
  std::uint64_t allocations = 0;
  for (int c = 0; c < 200; ++c) {
    drive.step();
    cast_scan(*map_, drive.lidar(), 0.01, drive.scan_noise, *scan_);
    const hal::alloc::Scope scope;
    mcl_->update(drive.odometry, drive.now_ns, *scan_, true, drive.mount);
    if (c == 100) mcl_->spread(drive.odometry, drive.now_ns);
    allocations += scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(mcl_->updates(), 60u);  // every 0.1 m
}

TEST(LocaliserConfig, BadCountsAndTermsAreRefused) {
  auto mcl = std::make_unique<MonteCarloLocaliser>();
  LocaliserConfig c;
  c.max_particles = MonteCarloLocaliser::kMaxParticles + 1;
  EXPECT_FALSE(mcl->configure(c));
  c = LocaliserConfig{};
  c.min_particles = 3000;
  EXPECT_FALSE(mcl->configure(c));
  c = LocaliserConfig{};
  c.alpha_fast = c.alpha_slow;
  EXPECT_FALSE(mcl->configure(c));
  c = LocaliserConfig{};
  c.lost_std_m = c.uncertain_std_m;
  EXPECT_FALSE(mcl->configure(c));
  EXPECT_TRUE(mcl->configure(LocaliserConfig{}));
  // No map: nothing to update against.
  hal::LidarScan scan;
  EXPECT_FALSE(mcl->update({}, 0, scan, true, {}));
}

}  // namespace
}  // namespace socnav::planner
