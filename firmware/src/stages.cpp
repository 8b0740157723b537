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

void ControlStage::run(const CycleContext& ctx) {
  const bool allowed = supervisor_.evaluate(snapshot_.status, ctx.world_now_ns);
  hal::VelocityCommand cmd = hal::VelocityCommand::stop(ctx.world_now_ns);
  // Only this cycle's request counts: a planner that did not run this cycle gets no motion.
  if (allowed && request_.valid && request_.cycle == ctx.cycle) {
    cmd.vx_mps = std::clamp(request_.vx_mps, -limits_.max_speed_mps, limits_.max_speed_mps);
    cmd.vy_mps = std::clamp(request_.vy_mps, -limits_.max_speed_mps, limits_.max_speed_mps);
    cmd.wz_radps =
        std::clamp(request_.wz_radps, -limits_.max_yaw_rate_radps, limits_.max_yaw_rate_radps);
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
