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

  s.odometry_is_new = io_.base->read_odometry(s.odometry) == hal::ReadResult::kNew;
  if (s.odometry_is_new) s.status.last_odometry_ns = s.odometry.stamp_ns;
  s.status.base = io_.base->health();
  (void)ctx;
}

namespace {

// Event ids of the plan stage.
constexpr std::uint16_t kEventPlanned = 300;
constexpr std::uint16_t kEventPlanFailed = 301;
constexpr std::uint16_t kEventArrived = 302;

}  // namespace

void PlanStage::run(const CycleContext& ctx) {
  const hal::Odometry& pose = snapshot_.odometry;
  if (navigation_.state() == NavigationState::kPlanPending) {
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
  target_.mode = navigation_.state() == NavigationState::kFollowing ? MotionMode::kFollowPath
                                                                     : MotionMode::kHold;
  target_.cycle = ctx.cycle;
  target_.written = true;
}

void ControlStage::run(const CycleContext& ctx) {
  const bool allowed = supervisor_.evaluate(snapshot_.status, ctx.world_now_ns);
  hal::VelocityCommand cmd = hal::VelocityCommand::stop(ctx.world_now_ns);
  // Only this cycle's target counts: a planner that did not run this cycle gets no motion.
  const bool go = target_.written && target_.cycle == ctx.cycle &&
                  target_.mode == MotionMode::kFollowPath;
  if (allowed && go) {
    const hal::Odometry& pose = snapshot_.odometry;
    const planner::FollowerCommand follow = navigation_.follow(pose.x_m, pose.y_m, pose.yaw_rad);
    cmd.vx_mps = std::clamp(static_cast<float>(follow.v_mps), -limits_.max_speed_mps,
                            limits_.max_speed_mps);
    cmd.wz_radps = std::clamp(static_cast<float>(follow.w_radps), -limits_.max_yaw_rate_radps,
                              limits_.max_yaw_rate_radps);
  }
  const hal::CommandResult result = io_.base->command(cmd);
  supervisor_.on_command_result(result, ctx.world_now_ns);
  last_command_ = cmd;
}

void ReportStage::run(const CycleContext& ctx) {
  TelemetrySample sample;
  sample.world_ns = ctx.world_now_ns;
  sample.x_m = static_cast<float>(snapshot_.odometry.x_m);
  sample.y_m = static_cast<float>(snapshot_.odometry.y_m);
  sample.yaw_rad = static_cast<float>(snapshot_.odometry.yaw_rad);
  sample.vx_cmd_mps = control_.last_command().vx_mps;
  sample.wz_cmd_radps = control_.last_command().wz_radps;
  sample.motion_allowed = supervisor_.motion_allowed();
  (void)history_.push(sample);  // full: the oldest sample goes, and the ring counts it
}

}  // namespace socnav::firmware
