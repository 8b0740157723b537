#include "socnav/perception/camera_worker.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/clock.hpp"

namespace socnav::perception {
namespace {

// Two boxes of one person: within a body's width across and a body's depth along the line of
// sight.
bool same_person(const PersonBox& a, const PersonBox& b) {
  const float across = std::fabs(std::remainder(a.bearing_rad - b.bearing_rad, 6.2831853f)) *
                       std::max(a.range_m, b.range_m);
  return across < 0.35f && std::fabs(a.range_m - b.range_m) < 0.45f;
}

}  // namespace

void CameraWorker::start(const CameraWorkerSetup& setup) {
  stop();
  setup_ = setup;
  gaze_.set_face_finder(setup.face_finder);
  gaze_.set_centre(setup.centre);
  search_ = SlicedPersonSearch(setup.search);
  if (setup.mode != CameraWorkerMode::kThread) return;
  if (!jobs_) jobs_ = std::make_unique<hal::TripleBuffer<Job>>();
  stop_ = false;
  thread_ = std::thread([this] { serve(); });
}

void CameraWorker::stop() {
  if (!thread_.joinable()) return;
  stop_ = true;
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
  thread_.join();
}

void CameraWorker::submit(const hal::RgbdFrame& frame, std::span<const PersonBox> laser_boxes) {
  ++submitted_;
  if (setup_.mode == CameraWorkerMode::kInline || !thread_.joinable()) {
    work(frame, laser_boxes);
    return;
  }
  Job& job = jobs_->back();
  job.frame.stamp_ns = frame.stamp_ns;
  job.frame.sequence = frame.sequence;
  job.frame.intrinsics = frame.intrinsics;
  const std::size_t pixels =
      std::min<std::size_t>(std::size_t{frame.intrinsics.width_px} * frame.intrinsics.height_px,
                            hal::RgbdFrame::kMaxPixels);
  std::copy_n(frame.rgb.begin(), 3 * pixels, job.frame.rgb.begin());
  if (setup_.people != nullptr)
    std::copy_n(frame.depth_mm.begin(), pixels, job.frame.depth_mm.begin());
  job.boxes.clear();
  for (const PersonBox& b : laser_boxes) {
    if (!job.boxes.try_push_back(b)) break;  // the finder's own capacity: never more
  }
  jobs_->publish();
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
}

const CameraJudgement* CameraWorker::take() {
  return judgements_.take() ? &judgements_.front() : nullptr;
}

void CameraWorker::add_camera_people(const hal::RgbdFrame& frame, CameraJudgement& j) {
  if (setup_.people == nullptr || !search_.search(frame, *setup_.people, probes_)) return;
  depth_people_.find(frame, setup_.camera_height_m, probes_.span(), found_);
  for (const PersonBox& box : found_) {
    const auto held = std::find_if(j.boxes.begin(), j.boxes.end(),
                                   [&](const PersonBox& b) { return same_person(b, box); });
    if (held == j.boxes.end() && !j.boxes.try_push_back(box)) ++over_capacity_;
  }
}

void CameraWorker::work(const hal::RgbdFrame& frame, std::span<const PersonBox> laser_boxes) {
  const hal::alloc::Scope heap;
  const hal::TimeNs cpu_start = hal::thread_cpu_time_ns();
  CameraJudgement& j = judgements_.back();
  j.frame_sequence = frame.sequence;
  j.stamp_ns = frame.stamp_ns;
  j.boxes.clear();
  for (const PersonBox& b : laser_boxes) {
    if (!j.boxes.try_push_back(b)) break;
  }
  j.laser_boxes = j.boxes.size();
  add_camera_people(frame, j);
  gaze_.estimate(frame, j.boxes.span(), std::span(j.faces).first(j.boxes.size()));
  j.heap_allocations = heap.allocations();
  j.cpu_ns = hal::thread_cpu_time_ns() - cpu_start;
  j.slices_searched = search_.slices_searched();
  j.search_failures = search_.failures();
  j.people_without_depth = search_.without_depth();
  j.people_over_capacity = over_capacity_;
  // Counted before it is published: whoever takes it then sees it counted.
  judged_.fetch_add(1, std::memory_order_relaxed);
  judgements_.publish();
}

void CameraWorker::serve() {
  std::uint32_t seen = 0;
  for (;;) {
    wake_.wait(seen, std::memory_order_acquire);  // until submit() or stop() moves the counter
    seen = wake_.load(std::memory_order_acquire);
    if (stop_) return;
    if (jobs_->take()) {
      const Job& job = jobs_->front();
      work(job.frame, job.boxes.span());
    }
  }
}

}  // namespace socnav::perception
