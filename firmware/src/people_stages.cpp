#include "socnav/firmware/people_stages.hpp"

namespace socnav::firmware {

void LegsStage::run(const CycleContext&) {
  if (snapshot_.scan_is_new) people_.detect(snapshot_.scan);
}

void TrackStage::run(const CycleContext&) {
  if (frame_.version() != frame_version_) {  // re-anchored: the old tracks are in another frame
    people_.reset();
    frame_version_ = frame_.version();
  }
  if (!snapshot_.scan_is_new) return;
  const hal::Odometry& o = snapshot_.odometry;
  const perception::Pose2 base{o.x_m, o.y_m, o.yaw_rad};
  const perception::Pose2 sensor = base * mount_;
  unexplained_.clear();
  for (const perception::PersonCandidate& c : people_.legs().people) {
    if (map_ != nullptr && map_tolerance_m_ > 0.0 && map_->width() > 0) {
      double x = 0.0, y = 0.0;
      sensor.to_world(c.x_m, c.y_m, x, y);
      if (map_->obstacle_near(x, y, map_tolerance_m_)) {
        ++map_explained_;
        continue;
      }
    }
    (void)unexplained_.try_push_back(c);  // same capacity as the detector's list
  }
  const CameraPeople& camera = *camera_;
  fusion_.fuse(unexplained_.span(), camera.people.span(), camera.valid, fused_);
  people_.track(snapshot_.scan.stamp_ns, sensor, fused_.people.span());
  people_.see_through(snapshot_.scan, sensor);
}

void AwarenessStage::configure(const perception::AwarenessConfig& config, double period_s) {
  integrator_ = perception::AwarenessIntegrator(config);
  period_s_ = period_s;
}

void AwarenessStage::run(const CycleContext&) {
  if (frame_.version() != frame_version_) {  // the tracks started afresh, and their ids
    integrator_.reset();
    frame_version_ = frame_.version();
  }
  const CameraPeople& camera = *camera_;
  samples_.clear();
  const perception::FusionResult& fused = track_.fused();
  for (const perception::Track& t : people_.tracker().tracks()) {
    perception::GazeSample s{t.id, -1.0};
    if (t.confirmed) {
      s.x_m = t.state(0);
      s.y_m = t.state(1);
    }
    if (camera.valid && t.updated && t.detection >= 0 &&
        static_cast<std::size_t>(t.detection) < fused.people.size()) {
      const int c = fused.camera_of[static_cast<std::size_t>(t.detection)];
      if (c >= 0 && static_cast<std::size_t>(c) < camera.people.size()) {
        s.p_gaze = camera.people[static_cast<std::size_t>(c)].p_gaze;
      }
    }
    (void)samples_.try_push_back(s);
  }
  integrator_.update(samples_.span(), period_s_);
}

}  // namespace socnav::firmware
