#pragma once
// Monte Carlo localisation on the map (Probabilistic Robotics, chapter 8; the design nav2's AMCL
// follows), in fixed memory:
// - particles moved by the odometry motion model when the base has moved far enough;
// - weighed by the likelihood field over a subset of the scan's beams;
// - as many kept as KLD-sampling asks for, between a minimum and a maximum, drawn by low-variance
//   resampling;
// - random poses in free space mixed in when the scans fit worse lately than they used to
//   (augmented MCL, w_slow and w_fast);
// - the weighted mean and covariance as the estimate, and from them a health: localised,
//   uncertain or lost.
// Standing still it updates only while it is not localised, every `stationary_update_s`: a
// robot stopped because it is lost must still be able to find itself again.
// A global search (spread) asks the robot to turn on the spot, and trusts a pose it finds only
// once the turn has shown the scan all round from there (GlobalSearch).
#include <array>
#include <cstdint>
#include <numbers>
#include <span>

#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/time.hpp"
#include "socnav/planner/kld_bins.hpp"
#include "socnav/planner/likelihood_field.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/odometry_motion_model.hpp"
#include "socnav/planner/planar_pose.hpp"

namespace socnav::planner {

// How many particles the localiser can hold (MonteCarloLocaliser::kMaxParticles).
inline constexpr std::uint32_t kParticleCapacity = 5000;

struct LocaliserConfig {
  std::uint32_t min_particles = 500;
  std::uint32_t max_particles = 2000;
  double kld_epsilon = 0.05;    // Fox's error bound
  double kld_z = 2.326;         // upper 0.99 quantile: the bound holds with 99 %
  double bin_xy_m = 0.5;        // KLD bins
  double bin_yaw_rad = 0.1745;  // 10 degrees
  MotionNoise motion;
  DriveModel drive = DriveModel::kOmnidirectional;  // the HSR's base steps sideways
  BeamModel beam;
  std::uint32_t beams = 60;        // beams weighed per update
  double update_distance_m = 0.1;  // moved this far, or turned this much, before an update
  double update_angle_rad = 0.1;
  double stationary_update_s = 0.3;
  // A stationary update moves each particle by this much noise instead of the motion model's
  // none: resampling alone only copies particles and could never refine a spread-out start.
  double stationary_jitter_m = 0.03;
  double stationary_jitter_rad = 0.03;
  double alpha_slow = 0.001;  // the long and short averages of the fit (augmented MCL)
  double alpha_fast = 0.1;
  double uncertain_std_m = 0.25;  // health: a position standard deviation above this is uncertain
  double uncertain_std_rad = 0.1745;
  double lost_std_m = 1.0;      // and above this lost
  double lost_fit_ratio = 0.3;  // or the short fit below this share of the long: lost
  // The scan's match at the estimate: the share of the weighed beams that end within
  // `match_distance_m` of a wall of the map. A tight cloud in the wrong place is as sure of
  // itself as one in the right place; only the scan tells them apart. Below `localised_match`
  // the robot is at best uncertain, below `lost_match` lost. People hide walls: the shares are
  // set for a fifth of the beams on people.
  double match_distance_m = 0.15;
  double localised_match = 0.8;
  double lost_match = 0.5;
  // While the scan matches worse than `localised_match` in an update standing still (the robot
  // stopped, not localised), at least this share of each resampling is random poses in free
  // space: a cloud that settled in the wrong place fits its scan well enough that augmented
  // MCL's averages see no fall, and must keep looking elsewhere. Not while driving: in a
  // sparse or repetitive place a random pose can fit a few beams better than the truth.
  double unmatched_random_share = 0.1;
  // Global localisation. A place the search finds is a candidate, not yet the robot's pose: in
  // a map that repeats itself a wrong place can fit one view as well as the right one. It is
  // borne out once the robot has turned `confirm_turn_rad` (summed, either way) since it was
  // found, every update in between localised and within `confirm_drift_m` and
  // `confirm_drift_rad` of the candidate as odometry carries it; until then the health stays
  // lost. A search that has confirmed nothing after `search_timeout_s` gives up:
  // the robot stands, lost, until set_pose or a new search.
  double confirm_turn_rad = 2.0 * std::numbers::pi;
  double confirm_drift_m = 0.3;
  double confirm_drift_rad = 0.35;
  double search_timeout_s = 180.0;
  // A disproved candidate, or a search that has turned this far since its particles scattered
  // without finding one (0: never), starts afresh: the particles scatter over the map again.
  // The cloud has settled by then, on a place that fits the turn's views only in part.
  double restart_turn_rad = 4.0 * std::numbers::pi;
  // Until it has a candidate, a search weighs each update's log-likelihood by this share (a
  // tempered, flatter likelihood) and keeps up to `search_max_particles`. Sixty sharp beams
  // multiplied single out one particle of thousands at once: a particle a degree or two off the
  // true pose, whose far beams miss their walls by decimetres, dies beside a wrong place that
  // fits this one view. Tempered, the near misses live on to be refined, and the views of the
  // turn, each weighed a little, decide between the places together.
  double search_likelihood_scale = 0.1;
  std::uint32_t search_max_particles = kParticleCapacity;
};

enum class LocaliserHealth : std::uint8_t { kNone, kLocalised, kUncertain, kLost };
const char* to_string(LocaliserHealth health);

// Where a global search stands: looking for a candidate (the particles scattered), turning to
// confirm one, or given up. kSearching and kConfirming ask for a turn on the spot.
enum class GlobalSearch : std::uint8_t { kNone, kSearching, kConfirming, kFailed };
const char* to_string(GlobalSearch search);

struct PoseCovariance {
  double xx = 0, xy = 0, yy = 0, yawyaw = 0;
  // The standard deviation along the covariance's longest axis in the plane.
  double position_std_m() const;
};

class MonteCarloLocaliser {
 public:
  static constexpr std::uint32_t kMaxParticles = kParticleCapacity;

  // Checks and keeps the configuration (particle counts within kMaxParticles, positive terms).
  hal::Status configure(const LocaliserConfig& config);
  // The map to localise on: its likelihood field is built here. Initialisation only (the
  // distance transform's scratch is heap). `map` outlives the localiser's use of it.
  hal::Status set_map(const ObstacleMap& map);
  bool has_map() const { return map_ != nullptr; }
  void reseed(std::uint64_t seed) { random_.reseed(seed); }
  const hal::Random& random() const { return random_; }

  // Particles spread normally round `pose` (standard deviations in metres and radians), where
  // the robot stands while its odometry reads `odometry`: the configured initial pose, or an
  // operator's set_pose. The next scan is weighed at once.
  void set_pose(const PlanarPose& pose, double std_xy_m, double std_yaw_rad,
                const PlanarPose& odometry);
  // Global localisation: particles spread uniformly over the map's free space, any heading, all
  // kMaxParticles of them (a place the robot could be needs a particle near it; the first
  // resampling keeps what KLD-sampling asks for, at most max_particles). A search starts at
  // `now_ns` (GlobalSearch).
  void spread(const PlanarPose& odometry, hal::TimeNs now_ns);

  // Where people stand in the scan (the lidar's frame): beams that end within kPersonM of one are
  // not weighed. People are not on the map; weighed, they only make the scan fit worse, and a
  // crowd could make a wrong place fit better.
  struct ScanPoint {
    float x_m, y_m;
  };
  static constexpr double kPersonM = 0.35;

  // One cycle: `odometry` is the base's pose in its odometry frame now, `scan` the latest scan
  // (new or not), `lidar_mount` the lidar on the base. Returns whether the filter updated.
  bool update(const PlanarPose& odometry, hal::TimeNs now_ns, const hal::LidarScan& scan,
              bool scan_is_new, const PlanarPose& lidar_mount,
              std::span<const ScanPoint> people = {});

  // The estimate at the last update, and the odometry pose it was made at: the pose now is the
  // estimate carried by the odometry since.
  const PlanarPose& estimate() const { return estimate_; }
  const PlanarPose& estimate_odometry() const { return odometry_at_update_; }
  const PoseCovariance& covariance() const { return covariance_; }
  LocaliserHealth health() const { return health_; }
  GlobalSearch search() const { return search_; }
  // The search wants the robot to turn on the spot: it has neither confirmed nor given up.
  bool wants_turn() const {
    return search_ != GlobalSearch::kNone && search_ != GlobalSearch::kFailed;
  }
  // Candidates the turn disproved, and searches confirmed, since configure.
  std::uint64_t rejected_candidates() const { return rejected_candidates_; }
  std::uint64_t confirmed_searches() const { return confirmed_searches_; }
  // Scatters of a search whose cloud a long turn brought to no candidate.
  std::uint64_t restarts() const { return restarts_; }
  std::uint32_t particle_count() const { return count_; }
  // The share of the last update's beams that matched the map at the estimate.
  double match_share() const { return match_share_; }
  std::uint64_t updates() const { return updates_; }
  std::uint64_t random_particles() const { return random_particles_; }
  // The short and long averages of the fit (per-beam likelihood).
  double w_fast() const { return w_fast_; }
  double w_slow() const { return w_slow_; }
  const LikelihoodField& field() const { return field_; }
  // Whether the beam from (x0, y0) to (x1, y1) went into what the map holds not free and out
  // again before its last match_distance_m: through a wall. A beam that runs along a wall's
  // face, a little into it, and ends there is no crossing. In a search such a beam does not
  // match.
  bool through_wall(double x0_m, double y0_m, double x1_m, double y1_m) const;
  const LocaliserConfig& config() const { return config_; }

 private:
  struct Particle {
    double x_m, y_m, yaw_rad, log_weight;
  };
  bool moved_enough(const PlanarPose& odometry) const;
  void move(const PlanarPose& odometry, bool stationary);
  // Returns the beams kept (0: nothing to weigh).
  std::uint32_t select_beams(const hal::LidarScan& scan, const PlanarPose& lidar_mount,
                             std::span<const ScanPoint> people);
  void weigh(std::uint32_t beams);
  void estimate_and_judge(std::uint32_t beams);
  // Particles over all the free space, a search starting afresh (spread, and a restart).
  void scatter(const PlanarPose& odometry);
  // The search's part of the health: a candidate is kept, confirmed or dropped. Returns whether
  // the search started afresh (the particles scattered).
  bool follow_search(const PlanarPose& odometry, double turned_rad);
  // Whether the estimate is `pose`, found when the odometry read `odometry_then`, carried by the
  // odometry since (within confirm_drift_m and confirm_drift_rad).
  bool estimate_agrees(const PlanarPose& pose, const PlanarPose& odometry_then,
                       const PlanarPose& odometry_now) const;
  void resample(bool inject_when_unmatched);
  std::uint32_t kld_count();
  bool random_free_pose(Particle& p);

  LocaliserConfig config_;
  const ObstacleMap* map_ = nullptr;
  LikelihoodField field_;
  KldBins bins_;
  hal::Random random_{1};

  std::array<Particle, kMaxParticles> particles_{};
  std::array<Particle, kMaxParticles> next_{};
  std::array<double, kMaxParticles> weights_{};     // normalised
  std::array<double, kMaxParticles> cumulative_{};  // their running sum, for draws by weight
  std::uint32_t count_ = 0;
  // The chosen beams' end points in the base frame.
  std::array<float, hal::LidarScan::kMaxBeams> beam_x_{}, beam_y_{};
  double lidar_x_m_ = 0.0, lidar_y_m_ = 0.0;  // where they start

  bool initialised_ = false;
  bool weigh_next_scan_ = false;  // after set_pose or spread
  PlanarPose odometry_at_update_;
  hal::TimeNs last_update_ns_ = 0;
  PlanarPose estimate_;
  PoseCovariance covariance_;
  LocaliserHealth health_ = LocaliserHealth::kNone;
  double w_slow_ = 0.0, w_fast_ = 0.0, fit_ = 0.0;
  double match_share_ = 0.0;
  std::uint64_t updates_ = 0;
  std::uint64_t random_particles_ = 0;

  GlobalSearch search_ = GlobalSearch::kNone;
  hal::TimeNs search_started_ns_ = 0;
  PlanarPose candidate_, candidate_odometry_;
  double turned_since_candidate_rad_ = 0.0;
  double searched_turn_rad_ = 0.0;  // since the particles last scattered
  std::uint64_t restarts_ = 0;
  std::uint64_t rejected_candidates_ = 0;
  std::uint64_t confirmed_searches_ = 0;
};

}  // namespace socnav::planner
