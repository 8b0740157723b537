#include "socnav/firmware/localise_stage.hpp"

#include <cmath>

namespace socnav::firmware {
namespace {

// A fixed seed: a run's particles are the same whenever its inputs are (replay).
constexpr std::uint64_t kLocaliserSeed = 0x6D636C;  // "mcl"

planner::PlanarPose planar(const hal::Odometry& o) {
  return {o.x_m, o.y_m, o.yaw_rad};
}

}  // namespace

hal::Status LocaliseStage::configure(const LocalisationConfig& c,
                                     const perception::Pose2& lidar_mount) {
  config_ = c;
  lidar_mount_ = lidar_mount;
  planner::LocaliserConfig l;
  l.min_particles = c.min_particles;
  l.max_particles = c.max_particles;
  l.beams = c.beams;
  l.update_distance_m = c.update_distance_m;
  l.update_angle_rad = c.update_angle_rad;
  l.beam.sigma_hit_m = c.sigma_hit_m;
  l.motion = {c.odometry_alpha[0], c.odometry_alpha[1], c.odometry_alpha[2], c.odometry_alpha[3],
              c.odometry_alpha[4]};
  l.drive = c.drive_model;
  l.uncertain_std_m = c.uncertain_std_m;
  l.lost_std_m = c.lost_std_m;
  l.localised_match = c.localised_match;
  l.lost_match = c.lost_match;
  l.search_timeout_s = c.search_timeout_s;
  l.search_likelihood_scale = c.search_likelihood_scale;
  l.search_max_particles = c.search_particles;
  // A base that does not turn to look cannot confirm a place by turning: its first fix counts.
  if (c.search_turn_radps <= 0.0) l.confirm_turn_rad = 0.0;
  map_version_ = 0;
  return localiser_.configure(l);
}

hal::Status LocaliseStage::prepare_map() {
  if (!config_.enabled || navigation_.map_version() == map_version_ ||
      navigation_.state() == planner::NavigationState::kNoMap) {
    return hal::Status::success();
  }
  map_version_ = 0;
  if (auto built = localiser_.set_map(navigation_.map()); !built) return built;
  map_version_ = navigation_.map_version();
  return hal::Status::success();
}

void LocaliseStage::reset() {
  localiser_.reseed(kLocaliserSeed);
  following_frame_ = false;
  global_requested_ = false;
  status_ = LocalisationStatus{};
}

void LocaliseStage::run(const CycleContext& ctx) {
  SensorSnapshot& s = snapshot_;
  status_.active = config_.enabled && map_version_ != 0 &&
                   map_version_ == navigation_.map_version() && frame_.anchored();
  if (!status_.active) {
    status_.health = planner::LocaliserHealth::kNone;
    s.status.localisation_lost = false;
    s.status.search_turn_radps = 0.0f;
    return;
  }
  // A new anchor that is not the localiser's own (the initial pose, a set_pose): the particles
  // start round it.
  if (!following_frame_ || frame_.version() != frame_version_) {
    localiser_.set_pose(planar(frame_.to_map(s.odometry_raw)), config_.initial_std_m,
                        config_.initial_std_rad, planar(s.odometry_raw));
    if (!following_frame_ && config_.start_global) global_requested_ = true;
    following_frame_ = true;
    frame_version_ = frame_.version();
  }
  if (global_requested_) {
    localiser_.spread(planar(s.odometry_raw), ctx.world_now_ns);
    global_requested_ = false;
  }
  people_points_.clear();
  for (const perception::PersonCandidate& c : people_.legs().people) {
    (void)people_points_.try_push_back({c.x_m, c.y_m});  // room for every candidate and track
  }
  // The tracks are in the map frame the track stage saw this cycle: the pose before this
  // stage's correction.
  const perception::Pose2 sensor =
      perception::Pose2{s.odometry.x_m, s.odometry.y_m, s.odometry.yaw_rad} * lidar_mount_;
  for (const perception::Track& t : people_.tracker().tracks()) {
    if (!t.confirmed) continue;
    double x = 0.0, y = 0.0;
    sensor.to_local(t.state.x(), t.state.y(), x, y);
    (void)people_points_.try_push_back({static_cast<float>(x), static_cast<float>(y)});
  }
  if (localiser_.update(planar(s.odometry_raw), ctx.world_now_ns, s.scan, s.scan_is_new,
                        {lidar_mount_.x_m, lidar_mount_.y_m, lidar_mount_.yaw_rad},
                        people_points_.span())) {
    const planner::PlanarPose& e = localiser_.estimate();
    const planner::PlanarPose& at = localiser_.estimate_odometry();
    hal::Odometry odometry_at = s.odometry_raw;
    odometry_at.x_m = at.x_m;
    odometry_at.y_m = at.y_m;
    odometry_at.yaw_rad = at.yaw_rad;
    frame_.correct({e.x_m, e.y_m, e.yaw_rad}, odometry_at, s.odometry_raw);
    frame_version_ = frame_.version();
    s.odometry = frame_.to_map(s.odometry_raw);
  }
  const planner::LocaliserHealth health = localiser_.health();
  status_.health = health;
  status_.position_std_m = localiser_.covariance().position_std_m();
  status_.heading_std_rad = std::sqrt(localiser_.covariance().yawyaw);
  status_.match_share = localiser_.match_share();
  status_.particles = localiser_.particle_count();
  status_.updates = localiser_.updates();
  status_.search = localiser_.search();
  if (health == planner::LocaliserHealth::kLost) ++status_.lost_cycles;
  s.status.localisation_lost = health == planner::LocaliserHealth::kLost;
  s.status.search_turn_radps =
      localiser_.wants_turn() ? static_cast<float>(config_.search_turn_radps) : 0.0f;
}

}  // namespace socnav::firmware
