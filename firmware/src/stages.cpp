#include "socnav/firmware/stages.hpp"

#include <algorithm>

namespace socnav::firmware {

void SenseStage::run(const CycleContext& ctx) {
  SensorSnapshot& s = snapshot_;
  s.scan_is_new = io_.lidar->read_latest(s.scan) == hal::ReadResult::kNew;
  if (s.scan_is_new) {
    s.status.last_scan_ns = s.scan.stamp_ns;
    ++s.scans_received;
  }
  s.status.lidar = io_.lidar->health();

  s.status.has_camera = io_.camera != nullptr;
  s.frame_is_new = false;
  if (io_.camera != nullptr) {
    s.frame_is_new = io_.camera->read_latest(s.frame) == hal::ReadResult::kNew;
    if (s.frame_is_new) {
      s.status.last_frame_ns = s.frame.stamp_ns;
      ++s.frames_received;
    }
    s.status.camera = io_.camera->health();
  }

  read_people(ctx.world_now_ns);

  const hal::TimeNs base_started_ns = io_.timing_clock->now_ns();
  s.odometry_is_new = io_.base->read_odometry(s.odometry_raw) == hal::ReadResult::kNew;
  if (s.odometry_is_new) {
    s.status.last_odometry_ns = s.odometry_raw.stamp_ns;
    if (!frame_.anchored())
      frame_.anchor(initial_pose_, s.odometry_raw, PoseSource::kConfiguration);
  }
  s.status.base = io_.base->health();
  base_reads_.add(io_.timing_clock->now_ns() - base_started_ns);
  s.odometry = frame_.anchored() ? frame_.to_map(s.odometry_raw) : s.odometry_raw;

  // Commands last, so that they see this cycle's pose; set_pose moves it at once.
  const std::uint32_t frame_version = frame_.version();
  channel_.service(commands_, ctx.world_now_ns);
  if (frame_.version() != frame_version) s.odometry = frame_.to_map(s.odometry_raw);
}

void SenseStage::read_people(hal::TimeNs now_ns) {
  SensorSnapshot& s = snapshot_;
  if (io_.people == nullptr) {
    s.camera_people.valid = false;
    return;
  }
  if (io_.people->read_latest(s.detected) == hal::ReadResult::kNew) {
    to_lidar_frame(s.detected, config_.camera_mount, config_.lidar_mount, s.camera_people);
  }
  s.camera_people.valid = people_fresh(io_.people->health().ok(), s.detected.stamp_ns, now_ns,
                                       config_.camera_timeout_ms);
}

namespace {

// Event ids of the plan stage.
constexpr std::uint16_t kEventPlanned = 300;
constexpr std::uint16_t kEventPlanFailed = 301;
constexpr std::uint16_t kEventAvoid = 302;
constexpr std::uint16_t kEventAvoidFailed = 303;

}  // namespace

void BeliefStage::run(const CycleContext& ctx) {
  std::size_t n = 0;
  for (const perception::Track& t : people_.tracker().tracks()) {
    if (!t.confirmed) continue;
    reports_[n++] = {t.id,
                     t.state(0),
                     t.state(1),
                     t.state(2),
                     t.state(3),
                     t.covariance(0, 0),
                     t.covariance(0, 1),
                     t.covariance(1, 1),
                     t.covariance(2, 2),
                     t.covariance(2, 3),
                     t.covariance(3, 3),
                     awareness_.planned_aware(t.id)};
  }
  // The belief follows the people whether or not the robot has somewhere to go.
  const bool following = navigation_.state() == planner::NavigationState::kFollowing;
  social_.build_belief(
      navigation_.social_frame(),
      following ? navigation_.social_path().span() : std::span<const planner::GridCell>{},
      navigation_.path_version(), snapshot_.odometry,
      std::span<const planner::PersonReport>(reports_.data(), n), ctx.world_now_ns);
}

void PlanStage::run(const CycleContext& ctx) {
  const hal::TimeNs started_ns = ctx.timing_clock->now_ns();
  const hal::Odometry& pose = snapshot_.odometry;
  if (navigation_.state() == planner::NavigationState::kPlanPending) {
    const hal::Status planned = navigation_.plan(pose.x_m, pose.y_m);
    if (planned) {
      events_.record(ctx.world_now_ns, hal::Severity::kInfo, kEventPlanned,
                     "path to (%.2f, %.2f): %zu cells, %.2f m (%s)", navigation_.goal_x_m(),
                     navigation_.goal_y_m(), navigation_.grid_path().size(),
                     navigation_.path().length_m, planner::to_string(navigation_.path().smoothing));
    } else {
      events_.record(ctx.world_now_ns, hal::Severity::kError, kEventPlanFailed, "no path: %s",
                     planned.error().message.c_str());
    }
  }
  bool go = navigation_.state() == planner::NavigationState::kFollowing;
  bool give_way = false;
  if (go && social_enabled_) {
    const hal::TimeNs deadline =
        std::min(ctx.deadline_ns - margin_ns_, started_ns + budget_ns_ - hal::kNsPerMs);
    const hal::Clock& clock = search_clock_ != nullptr ? *search_clock_ : *ctx.timing_clock;
    decision_ = social_.decide(clock, deadline, ctx.world_now_ns, control_.held_by_field,
                               replaying_ ? &replay_cut_ : nullptr);
    ++counts_[static_cast<int>(decision_.action)];
    trials_total_ += decision_.trials;
    trials_min_ = std::min(trials_min_, decision_.trials);
    trials_max_ = std::max(trials_max_, decision_.trials);
    if (decision_.deadline_reached) ++deadline_cuts_;
    if (decision_.walker_guard_held) ++walker_guard_holds_;
    if (decision_.passage_go) ++passage_goes_;
    // Avoid goes on along the new path; with no way round the robot goes on waiting.
    const planner::SocialAction a = decision_.action;
    go = a == planner::SocialAction::kGo || a == planner::SocialAction::kSlow ||
         a == planner::SocialAction::kSideLeft || a == planner::SocialAction::kSideRight ||
         (a == planner::SocialAction::kAvoid && avoid(ctx));
    target_.speed_scale = a == planner::SocialAction::kAvoid ? 1.0 : decision_.speed_scale;
    target_.lateral_offset_m =
        a == planner::SocialAction::kAvoid ? 0.0 : decision_.lateral_offset_m;
    give_way = a == planner::SocialAction::kGiveWay;
    target_.step_vx_mps = decision_.give_way_vx_mps;
    target_.step_vy_mps = decision_.give_way_vy_mps;
  } else {
    target_.speed_scale = 1.0;
    target_.lateral_offset_m = 0.0;
  }
  replaying_ = false;
  target_.mode = give_way ? MotionMode::kGiveWay : go ? MotionMode::kFollowPath : MotionMode::kHold;
  target_.cycle = ctx.cycle;
  target_.written = true;
  // A path new since the last cycle (planned here, replanned by Avoid, or set before the loop
  // ran) is prepared for the social planner here, in this stage's budget, not the belief's.
  if (social_enabled_ && navigation_.state() == planner::NavigationState::kFollowing &&
      social_.prepared_path_version() != navigation_.path_version()) {
    social_.prepare_path(navigation_.path(), navigation_.map(), navigation_.path_version());
  }
}

bool PlanStage::avoid(const CycleContext& ctx) {
  std::array<planner::PersonPosition, perception::PersonTracker::kMaxTracks> people{};
  std::size_t n = 0;
  // Round each person by their own collision radius, so the new path passes politely.
  const planner::SocialModelConfig& m = social_.config().model;
  for (const perception::Track& t : people_.tracker().tracks()) {
    if (!t.confirmed) continue;
    const bool aware = awareness_.planned_aware(t.id);
    people[n++] = {t.state(0), t.state(1), m.collision_radius_m(aware)};
  }
  const hal::Odometry& pose = snapshot_.odometry;
  const hal::Status replanned = navigation_.avoid(
      std::span<const planner::PersonPosition>(people.data(), n), pose.x_m, pose.y_m);
  if (replanned) {
    events_.record(ctx.world_now_ns, hal::Severity::kInfo, kEventAvoid,
                   "blocked: replanned round %zu people (%s)", n,
                   navigation_.last_avoid_was_local() ? "local window" : "whole map");
    return true;
  }
  events_.record(ctx.world_now_ns, hal::Severity::kWarning, kEventAvoidFailed,
                 "blocked, no way round: %s", replanned.error().message.c_str());
  return false;
}

void ControlStage::run(const CycleContext& ctx) {
  const bool allowed = supervisor_.evaluate(snapshot_.status, ctx.world_now_ns);
  hal::VelocityCommand cmd = hal::VelocityCommand::stop(ctx.world_now_ns);
  // Only this cycle's target counts: a planner that did not run this cycle gets no motion.
  const bool current = target_.written && target_.cycle == ctx.cycle;
  const bool go = current && target_.mode == MotionMode::kFollowPath;
  status_.held_by_field = false;
  if (allowed && current && target_.mode == MotionMode::kGiveWay) {
    cmd = give_way_command(ctx.world_now_ns);
  } else if (allowed && go) {
    const hal::Odometry& pose = snapshot_.odometry;
    const planner::FollowerCommand follow = navigation_.follow(
        pose.x_m, pose.y_m, pose.yaw_rad, {target_.speed_scale, target_.lateral_offset_m});
    cmd.vx_mps =
        std::clamp(static_cast<float>(follow.v_mps), -limits_.max_speed_mps, limits_.max_speed_mps);
    if (cmd.vx_mps > 0.0f &&
        protective_field_blocked(snapshot_.scan, lidar_mount_, {pose.x_m, pose.y_m, pose.yaw_rad},
                                 cmd.vx_mps, 0.0, navigation_.map(), field_)) {
      cmd.vx_mps = 0.0f;
      status_.held_by_field = true;
      ++protective_stops_;
    }
    cmd.wz_radps = std::clamp(static_cast<float>(follow.w_radps), -limits_.max_yaw_rate_radps,
                              limits_.max_yaw_rate_radps);
  } else if (!allowed && snapshot_.status.search_turn_radps > 0.0f &&
             supervisor_.turn_on_spot_allowed()) {
    cmd.wz_radps = std::min(snapshot_.status.search_turn_radps, limits_.max_yaw_rate_radps);
  }
  const hal::TimeNs base_started_ns = io_.timing_clock->now_ns();
  const hal::CommandResult result = io_.base->command(cmd);
  base_commands_.add(io_.timing_clock->now_ns() - base_started_ns);
  supervisor_.on_command_result(result, ctx.world_now_ns);
  status_.command = cmd;
  status_.motion_allowed = supervisor_.motion_allowed();
  status_.cycle = ctx.cycle;
}

hal::VelocityCommand ControlStage::give_way_command(hal::TimeNs now_ns) {
  hal::VelocityCommand cmd = hal::VelocityCommand::stop(now_ns);
  const hal::Odometry& pose = snapshot_.odometry;
  // The step in the base's own frame; it does not turn.
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  double vx = c * target_.step_vx_mps + s * target_.step_vy_mps;
  double vy = -s * target_.step_vx_mps + c * target_.step_vy_mps;
  const double speed = std::hypot(vx, vy);
  if (speed <= 0.0) return cmd;
  if (speed > limits_.max_speed_mps) {
    vx *= limits_.max_speed_mps / speed;
    vy *= limits_.max_speed_mps / speed;
  }
  if (protective_field_blocked(snapshot_.scan, lidar_mount_, {pose.x_m, pose.y_m, pose.yaw_rad},
                               std::hypot(vx, vy), std::atan2(vy, vx), navigation_.map(), field_)) {
    status_.held_by_field = true;
    ++protective_stops_;
    return cmd;
  }
  cmd.vx_mps = static_cast<float>(vx);
  cmd.vy_mps = static_cast<float>(vy);
  return cmd;
}

void ReportStage::run(const CycleContext& ctx) {
  TelemetrySample sample;
  sample.world_ns = ctx.world_now_ns;
  sample.x_m = static_cast<float>(snapshot_.odometry.x_m);
  sample.y_m = static_cast<float>(snapshot_.odometry.y_m);
  sample.yaw_rad = static_cast<float>(snapshot_.odometry.yaw_rad);
  sample.vx_cmd_mps = control_.command.vx_mps;
  sample.wz_cmd_radps = control_.command.wz_radps;
  sample.motion_allowed = control_.motion_allowed;
  (void)history_.push(sample);  // full: the oldest sample goes, and the ring counts it
  channel_.publish(status_, ctx.world_now_ns);
}

}  // namespace socnav::firmware
