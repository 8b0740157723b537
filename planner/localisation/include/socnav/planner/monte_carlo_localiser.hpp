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
#include <array>
#include <cstdint>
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

struct LocaliserConfig {
  std::uint32_t min_particles = 500;
  std::uint32_t max_particles = 2000;
  double kld_epsilon = 0.05;    // Fox's error bound
  double kld_z = 2.326;         // upper 0.99 quantile: the bound holds with 99 %
  double bin_xy_m = 0.5;        // KLD bins
  double bin_yaw_rad = 0.1745;  // 10 degrees
  MotionNoise motion;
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
};

enum class LocaliserHealth : std::uint8_t { kNone, kLocalised, kUncertain, kLost };
const char* to_string(LocaliserHealth health);

struct PoseCovariance {
  double xx = 0, xy = 0, yy = 0, yawyaw = 0;
  // The standard deviation along the covariance's longest axis in the plane.
  double position_std_m() const;
};

class MonteCarloLocaliser {
 public:
  static constexpr std::uint32_t kMaxParticles = 5000;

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
  // resampling keeps what KLD-sampling asks for, at most max_particles).
  void spread(const PlanarPose& odometry);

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
  std::uint32_t particle_count() const { return count_; }
  // The share of the last update's beams that matched the map at the estimate.
  double match_share() const { return match_share_; }
  std::uint64_t updates() const { return updates_; }
  std::uint64_t random_particles() const { return random_particles_; }
  // The short and long averages of the fit (per-beam likelihood).
  double w_fast() const { return w_fast_; }
  double w_slow() const { return w_slow_; }
  const LikelihoodField& field() const { return field_; }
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
  void resample(bool stationary);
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
};

}  // namespace socnav::planner
