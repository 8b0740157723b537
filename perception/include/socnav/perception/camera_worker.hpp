#pragma once
// The camera path's slow work, where it runs: the sliced whole-frame search for people the laser
// does not see (HOG or YOLO) and the judging of every head's gaze (with a learned face finder:
// BlazeFace through cv::dnn takes a few milliseconds a head and allocates on every call, which the
// loop's thread may not).
// On its own thread, the worker takes each frame the loop hands over and publishes its judgement;
// the loop takes the newest judgement back a cycle or so later. Neither ever waits for the other
// (triple buffers both ways, an atomic counter to wake the worker). The worker runs at the
// process's ordinary priority, so under SCHED_FIFO the loop's thread always comes first. A frame
// handed over before the worker took the one before is superseded: it works on the newest.
// Inline, the same work runs at once in the caller: for the head box alone (no allocation, well
// inside the stage's budget), and in simulation and tests, where a result must not depend on how
// the threads happened to run.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <thread>

#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/hal/triple_buffer.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/head_gaze.hpp"
#include "socnav/perception/sliced_person_search.hpp"

namespace socnav::perception {

// One frame's people, with their heads judged: first those found where the laser pointed (in
// the order they were handed over), then those the camera's own search found that the laser's
// did not already hold.
struct CameraJudgement {
  std::uint32_t frame_sequence = 0;
  hal::TimeNs stamp_ns = 0;
  DepthPersonFinder::Boxes boxes;
  std::size_t laser_boxes = 0;  // boxes[0, laser_boxes) came from the laser's candidates
  std::array<FaceGaze, DepthPersonFinder::kMaxBoxes> faces{};  // faces[i] for boxes[i]
  // What the work cost on the thread that did it.
  std::uint64_t heap_allocations = 0;
  hal::TimeNs cpu_ns = 0;
  // The search's running totals, as of this frame.
  std::uint64_t slices_searched = 0;
  std::uint64_t search_failures = 0;
  std::uint64_t people_without_depth = 0;
  std::uint64_t people_over_capacity = 0;  // found, not held: the frame's list was full
};

enum class CameraWorkerMode : std::uint8_t { kInline, kThread };

struct CameraWorkerSetup {
  CameraWorkerMode mode = CameraWorkerMode::kInline;
  FaceFinder* face_finder = nullptr;    // null: the head box is the face
  ImagePersonFinder* people = nullptr;  // null: no search of the camera's own
  CentreRectangle centre;
  SlicedSearchConfig search;
  float camera_height_m = 1.0f;
};

class CameraWorker {
 public:
  CameraWorker() = default;
  ~CameraWorker() { stop(); }
  CameraWorker(const CameraWorker&) = delete;
  CameraWorker& operator=(const CameraWorker&) = delete;

  // Before the loop (the thread and its frame buffers are allocated here). The finders, if
  // given, are used by the worker's thread alone from now on. Stops a thread started before.
  void start(const CameraWorkerSetup& setup);
  // Joins the thread (also done by the destructor and by start()).
  void stop();
  CameraWorkerMode mode() const { return setup_.mode; }
  // A new run: the search starts again at its first slice (inline; the thread's carries on).
  void reset() {
    if (setup_.mode == CameraWorkerMode::kInline) search_.reset();
  }

  // The loop's side. submit() hands over a frame and the people found in it where the laser
  // pointed: inline it works on them at once; on the thread it copies the frame (its depth too
  // when the camera searches for people of its own) into a preallocated buffer and wakes the
  // worker.
  void submit(const hal::RgbdFrame& frame, std::span<const PersonBox> laser_boxes);
  // The newest judgement not taken before, or nullptr. Valid until the next take().
  const CameraJudgement* take();

  // Frames handed over, frames judged, and frames superseded before the worker reached them.
  std::uint64_t submitted() const { return submitted_; }
  std::uint64_t judged() const { return judged_.load(std::memory_order_relaxed); }
  std::uint64_t superseded() const { return jobs_ ? jobs_->superseded() : 0; }

 private:
  struct Job {
    hal::RgbdFrame frame;
    DepthPersonFinder::Boxes boxes;
  };

  void work(const hal::RgbdFrame& frame, std::span<const PersonBox> laser_boxes);
  void add_camera_people(const hal::RgbdFrame& frame, CameraJudgement& j);
  void serve();  // the worker's thread

  CameraWorkerSetup setup_;
  HeadGaze gaze_;
  SlicedPersonSearch search_;
  DepthPersonFinder depth_people_;
  SlicedPersonSearch::Probes probes_;
  DepthPersonFinder::Boxes found_;
  std::unique_ptr<hal::TripleBuffer<Job>> jobs_;  // made by start(), thread mode only
  hal::TripleBuffer<CameraJudgement> judgements_;
  std::thread thread_;
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<bool> stop_{false};
  std::uint64_t submitted_ = 0;
  std::atomic<std::uint64_t> judged_{0};
  std::uint64_t over_capacity_ = 0;  // the worker's
};

}  // namespace socnav::perception
