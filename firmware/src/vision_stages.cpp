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
  face_finder_name_ = worker.face_finder != nullptr ? worker.face_finder->name() : "head box";
  people_finder_name_ = worker.people != nullptr ? worker.people->name() : "none";
  worker_.start(worker);
  reset();
  heads_judged_ = heads_seen_ = 0;
  camera_only_people_ = slices_searched_ = search_failures_ = people_without_depth_ = 0;
  people_over_capacity_ = 0;
  judgement_heap_max_ = 0;
  judgement_cpu_max_ns_ = 0;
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
    judgement_heap_max_ = std::max(judgement_heap_max_, j->heap_allocations);
    judgement_cpu_max_ns_ = std::max(judgement_cpu_max_ns_, j->cpu_ns);
    camera_only_people_ += j->boxes.size() - j->laser_boxes;
    slices_searched_ = j->slices_searched;
    search_failures_ = j->search_failures;
    people_without_depth_ = j->people_without_depth;
    people_over_capacity_ = j->people_over_capacity;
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
        ++heads_seen_;
        if (j->faces[i].eyes_found) ++heads_judged_;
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
  GazeReport r;
  r.wired = true;
  r.face_finder = face_finder_name_;
  r.people_finder = people_finder_name_;
  r.slices_searched = slices_searched_;
  r.search_failures = search_failures_;
  r.camera_only_people = camera_only_people_;
  r.people_without_depth = people_without_depth_;
  r.people_over_capacity = people_over_capacity_;
  r.on_worker_thread = worker_.mode() == perception::CameraWorkerMode::kThread;
  r.frames_judged = worker_.judged();
  r.frames_superseded = worker_.superseded();
  r.heads_seen = heads_seen_;
  r.heads_judged = heads_judged_;
  r.heap_per_frame_max = judgement_heap_max_;
  r.cpu_per_frame_max_ms = static_cast<double>(judgement_cpu_max_ns_) * 1e-6;
  return r;
}

}  // namespace socnav::firmware
