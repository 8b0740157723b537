#include "socnav/firmware/vision_stages.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {

void PersonsStage::run(const CycleContext&) {
  if (!snapshot_.frame_is_new) return;
  // Each leg candidate (lidar frame) as a place to look, in the camera's frame.
  probes_.clear();
  for (const perception::PersonCandidate& c : people_.legs().people) {
    double bx = 0.0, by = 0.0, x = 0.0, y = 0.0;
    config_.lidar_mount.to_world(c.x_m, c.y_m, bx, by);
    config_.camera_mount.to_local(bx, by, x, y);
    if (!probes_.try_push_back(
            {static_cast<float>(std::atan2(y, x)), static_cast<float>(std::hypot(x, y))})) {
      break;  // the same capacity as the leg detector's list
    }
  }
  finder_.find(snapshot_.frame, config_.camera_height_m, probes_.span(), boxes_);
  boxes_frame_ = snapshot_.frame.sequence;
  has_boxes_ = true;
}

void GazeStage::configure(const VisionConfig& config, perception::CameraWorkerSetup worker) {
  config_ = config;
  worker.centre = config.centre;
  worker.camera_height_m = config.camera_height_m;
  figures_ = GazeReport{};
  figures_.wired = true;
  if (worker.face_finder != nullptr) figures_.face_finder = worker.face_finder->name();
  if (worker.people != nullptr) figures_.people_finder = worker.people->name();
  figures_.on_worker_thread = worker.mode == perception::CameraWorkerMode::kThread;
  worker_.start(worker);
  reset();
}

void GazeStage::reset() {
  people_ = CameraPeople{};
  detected_ = hal::DetectedPeople{};
  detected_.stamp_ns = -1;
  submitted_any_ = false;
  // A judgement of the run before is not this run's: drop it.
  (void)worker_.take();
  worker_.reset();
}

void GazeStage::run(const CycleContext& ctx) {
  const hal::RgbdFrame& frame = snapshot_.frame;
  // Once per frame, and only boxes found in the frame the snapshot holds: a skipped persons
  // stage leaves boxes of an older frame, whose heads are elsewhere in this one.
  const bool boxes_match = persons_.has_boxes() && persons_.boxes_frame() == frame.sequence;
  if (boxes_match && !(submitted_any_ && submitted_frame_ == frame.sequence)) {
    submitted_any_ = true;
    submitted_frame_ = frame.sequence;
    worker_.submit(frame, persons_.boxes().span());
  }
  if (const perception::CameraJudgement* j = worker_.take()) {
    GazeReport& f = figures_;
    f.heap_per_frame_max = std::max(f.heap_per_frame_max, j->heap_allocations);
    f.cpu_per_frame_max_ms = std::max(f.cpu_per_frame_max_ms, hal::ns_to_ms(j->cpu_ns));
    f.camera_only_people += j->boxes.size() - j->laser_boxes;
    f.slices_searched = j->slices_searched;
    f.search_failures = j->search_failures;
    f.people_without_depth = j->people_without_depth;
    f.people_over_capacity = j->people_over_capacity;
    detected_.stamp_ns = j->stamp_ns;
    detected_.people.clear();
    for (std::size_t i = 0; i < j->boxes.size(); ++i) {
      const perception::PersonBox& box = j->boxes[i];
      hal::DetectedPerson p;
      p.bearing_rad = box.bearing_rad;
      p.range_m = box.range_m;
      // A head the image cuts is not judged (negative): out of view is not looking away.
      p.p_gaze = box.head.empty() ? -1.0 : j->faces[i].p_gaze;
      if (!box.head.empty()) {
        ++figures_.heads_seen;
        if (j->faces[i].eyes_found) ++figures_.heads_judged;
      }
      if (!detected_.people.try_push_back(p)) break;
    }
    to_lidar_frame(detected_, config_.camera_mount, config_.lidar_mount, people_);
  }
  // By the frame the people were judged in, not the newest: a skipped stage, or the worker,
  // leaves older ones.
  people_.valid = people_fresh(snapshot_.status.has_camera && snapshot_.status.camera.ok(),
                               detected_.stamp_ns, ctx.world_now_ns, config_.camera_timeout_ms);
}

GazeReport GazeStage::report() const {
  GazeReport r = figures_;
  r.frames_judged = worker_.judged();
  r.frames_superseded = worker_.superseded();
  return r;
}

}  // namespace socnav::firmware
