#pragma once
// Where the gaze stage's judging runs. A learned face finder (BlazeFace through cv::dnn) takes a
// few milliseconds a head and allocates on every call, which the loop's thread may not. On its
// own thread, HeadGaze judges each frame the loop hands over, and the loop takes the newest
// judgement back a cycle or so later; neither ever waits for the other (triple buffers both ways,
// an atomic counter to wake the worker). The worker runs at the process's ordinary priority, so
// under SCHED_FIFO the loop's thread always comes first. A frame handed over before the worker
// took the one before is superseded: it judges the newest.
// Inline, the same judging runs at once in the caller: for the head box alone (no allocation,
// well inside the stage's budget), and in simulation and tests, where a result must not depend on
// how the threads happened to run.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <thread>

#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/hal/triple_buffer.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/head_gaze.hpp"

namespace socnav::perception {

// One frame's heads, judged.
struct GazeJudgement {
  std::uint32_t frame_sequence = 0;
  hal::TimeNs stamp_ns = 0;
  DepthPersonFinder::Boxes boxes;
  std::array<FaceGaze, DepthPersonFinder::kMaxBoxes> faces{};  // faces[i] for boxes[i]
  // What the judging cost on the thread that ran it.
  std::uint64_t heap_allocations = 0;
  hal::TimeNs cpu_ns = 0;
};

enum class GazeWorkerMode : std::uint8_t { kInline, kThread };

class GazeWorker {
 public:
  GazeWorker() = default;
  ~GazeWorker() { stop(); }
  GazeWorker(const GazeWorker&) = delete;
  GazeWorker& operator=(const GazeWorker&) = delete;

  // Before the loop (the thread and its frame buffers are allocated here). A finder, if given,
  // is used by the worker's thread alone from now on. Stops a thread started before.
  void start(GazeWorkerMode mode, FaceFinder* finder, const CentreRectangle& centre);
  // Joins the thread (also done by the destructor and by start()).
  void stop();
  GazeWorkerMode mode() const { return mode_; }

  // The loop's side. submit() hands over a frame's heads: inline it judges them at once; on the
  // thread it copies the frame's colour into a preallocated buffer and wakes the worker.
  void submit(const hal::RgbdFrame& frame, std::span<const PersonBox> boxes);
  // The newest judgement not taken before, or nullptr. Valid until the next take().
  const GazeJudgement* take();

  // Frames handed over, frames judged, and frames superseded before the worker reached them.
  std::uint64_t submitted() const { return submitted_; }
  std::uint64_t judged() const { return judged_.load(std::memory_order_relaxed); }
  std::uint64_t superseded() const { return jobs_ ? jobs_->superseded() : 0; }

 private:
  struct Job {
    hal::RgbdFrame frame;  // the colour only: the depth is not copied
    DepthPersonFinder::Boxes boxes;
  };

  void judge(const hal::RgbdFrame& frame, std::span<const PersonBox> boxes);
  void serve();  // the worker's thread

  GazeWorkerMode mode_ = GazeWorkerMode::kInline;
  HeadGaze gaze_;
  std::unique_ptr<hal::TripleBuffer<Job>> jobs_;  // made by start(), thread mode only
  hal::TripleBuffer<GazeJudgement> judgements_;
  std::thread thread_;
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<bool> stop_{false};
  std::uint64_t submitted_ = 0;
  std::atomic<std::uint64_t> judged_{0};
};

}  // namespace socnav::perception
