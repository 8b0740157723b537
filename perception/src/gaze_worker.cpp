#include "socnav/perception/gaze_worker.hpp"

#include <algorithm>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/clock.hpp"

namespace socnav::perception {

void GazeWorker::start(GazeWorkerMode mode, FaceFinder* finder, const CentreRectangle& centre) {
  stop();
  mode_ = mode;
  gaze_.set_face_finder(finder);
  gaze_.set_centre(centre);
  if (mode != GazeWorkerMode::kThread) return;
  if (!jobs_) jobs_ = std::make_unique<hal::TripleBuffer<Job>>();
  stop_ = false;
  thread_ = std::thread([this] { serve(); });
}

void GazeWorker::stop() {
  if (!thread_.joinable()) return;
  stop_ = true;
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
  thread_.join();
}

void GazeWorker::submit(const hal::RgbdFrame& frame, std::span<const PersonBox> boxes) {
  ++submitted_;
  if (mode_ == GazeWorkerMode::kInline || !thread_.joinable()) {
    judge(frame, boxes);
    return;
  }
  Job& job = jobs_->back();
  job.frame.stamp_ns = frame.stamp_ns;
  job.frame.sequence = frame.sequence;
  job.frame.intrinsics = frame.intrinsics;
  const std::size_t bytes =
      std::size_t{3} * frame.intrinsics.width_px * std::size_t{frame.intrinsics.height_px};
  std::copy_n(frame.rgb.begin(), std::min(bytes, frame.rgb.size()), job.frame.rgb.begin());
  job.boxes.clear();
  for (const PersonBox& b : boxes) {
    if (!job.boxes.try_push_back(b)) break;  // the finder's own capacity: never more
  }
  jobs_->publish();
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
}

const GazeJudgement* GazeWorker::take() {
  return judgements_.take() ? &judgements_.front() : nullptr;
}

void GazeWorker::judge(const hal::RgbdFrame& frame, std::span<const PersonBox> boxes) {
  const hal::alloc::Scope heap;
  const hal::TimeNs cpu_start = hal::thread_cpu_time_ns();
  GazeJudgement& j = judgements_.back();
  j.frame_sequence = frame.sequence;
  j.stamp_ns = frame.stamp_ns;
  j.boxes.clear();
  for (const PersonBox& b : boxes) {
    if (!j.boxes.try_push_back(b)) break;
  }
  gaze_.estimate(frame, j.boxes.span(), std::span(j.faces).first(j.boxes.size()));
  j.heap_allocations = heap.allocations();
  j.cpu_ns = hal::thread_cpu_time_ns() - cpu_start;
  judgements_.publish();
  judged_.fetch_add(1, std::memory_order_relaxed);
}

void GazeWorker::serve() {
  std::uint32_t seen = 0;
  for (;;) {
    wake_.wait(seen, std::memory_order_acquire);  // until submit() or stop() moves the counter
    seen = wake_.load(std::memory_order_acquire);
    if (stop_) return;
    if (jobs_->take()) {
      const Job& job = jobs_->front();
      judge(job.frame, job.boxes.span());
    }
  }
}

}  // namespace socnav::perception
