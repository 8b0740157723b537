// The gaze worker: judging on a thread of its own gives what judging inline gives, the loop's
// side of it never allocates, and a finder that allocates is charged to the worker's thread.
#include "socnav/perception/gaze_worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "head_scene.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::perception {
namespace {

// Stands for a learned detector: allocates on every call, as cv::dnn does, and calls the head box
// the face.
class AllocatingFinder final : public FaceFinder {
 public:
  bool find(const hal::RgbdFrame&, const PixelRect& head, FaceObservation& face) override {
    std::vector<float> scratch(1024, 0.0f);  // what a network's forward pass would allocate
    face.box = head;
    face.score = scratch.size() > 0 ? 1.0f : 0.0f;
    return true;
  }
  const char* name() const override { return "allocating"; }
};

struct Frame {
  test::Scene scene{2.5};
  DepthPersonFinder::Boxes boxes;
  Frame() {
    const std::array<PersonProbe, 2> probes{scene.probe(0), scene.probe(1)};
    DepthPersonFinder finder;
    finder.find(scene.camera->latest(), 1.0f, probes, boxes);
  }
  const hal::RgbdFrame& rgbd() const { return scene.camera->latest(); }
};

// Waits (a bounded while) for the worker's judgement.
const GazeJudgement* wait_for_judgement(GazeWorker& worker) {
  for (int i = 0; i < 2000; ++i) {
    if (const GazeJudgement* j = worker.take()) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return nullptr;
}

TEST(GazeWorker, JudgesOnItsThreadWhatItJudgesInline) {
  const Frame frame;
  ASSERT_EQ(frame.boxes.size(), 2u);
  AllocatingFinder finder;
  auto inline_worker = std::make_unique<GazeWorker>();
  inline_worker->start(GazeWorkerMode::kInline, &finder, {});
  inline_worker->submit(frame.rgbd(), frame.boxes.span());
  const GazeJudgement* inline_judgement = inline_worker->take();
  ASSERT_NE(inline_judgement, nullptr);
  EXPECT_EQ(inline_worker->take(), nullptr);  // taken once

  auto worker = std::make_unique<GazeWorker>();
  worker->start(GazeWorkerMode::kThread, &finder, {});
  std::uint64_t loop_allocations = 0;
  {
    const hal::alloc::Scope heap;
    worker->submit(frame.rgbd(), frame.boxes.span());
    loop_allocations = heap.allocations();
  }
  const GazeJudgement* j = wait_for_judgement(*worker);
  ASSERT_NE(j, nullptr) << "no judgement within 2 s";
  EXPECT_EQ(loop_allocations, 0u);
  EXPECT_EQ(j->frame_sequence, frame.rgbd().sequence);
  EXPECT_EQ(j->stamp_ns, frame.rgbd().stamp_ns);
  ASSERT_EQ(j->boxes.size(), inline_judgement->boxes.size());
  for (std::size_t i = 0; i < j->boxes.size(); ++i) {
    EXPECT_EQ(j->faces[i].p_gaze, inline_judgement->faces[i].p_gaze) << i;
    EXPECT_EQ(j->faces[i].eyes.left_centre.x, inline_judgement->faces[i].eyes.left_centre.x) << i;
    EXPECT_EQ(j->faces[i].eyes.right_centre.y, inline_judgement->faces[i].eyes.right_centre.y) << i;
  }
  // The finder's allocations are the worker's, and they are reported.
  EXPECT_GE(j->heap_allocations, 2u);
  EXPECT_GT(j->cpu_ns, 0);
  EXPECT_EQ(worker->submitted(), 1u);
  EXPECT_EQ(worker->judged(), 1u);
  worker->stop();
  EXPECT_EQ(worker->mode(), GazeWorkerMode::kThread);
}

TEST(GazeWorker, TakingNeverAllocatesAndAStoppedWorkerJudgesInline) {
  const Frame frame;
  AllocatingFinder finder;
  auto worker = std::make_unique<GazeWorker>();
  worker->start(GazeWorkerMode::kThread, &finder, {});
  std::uint64_t allocations = 0;
  for (int i = 0; i < 50; ++i) {
    const hal::alloc::Scope heap;
    worker->submit(frame.rgbd(), frame.boxes.span());
    (void)worker->take();
    allocations += heap.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  // Everything handed over is judged or superseded by a newer frame.
  for (int i = 0; i < 2000 && worker->judged() + worker->superseded() < 50; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(worker->judged() + worker->superseded(), 50u);
  worker->stop();
  (void)worker->take();
  // Without its thread the worker judges at once.
  worker->submit(frame.rgbd(), frame.boxes.span());
  EXPECT_NE(worker->take(), nullptr);
}

}  // namespace
}  // namespace socnav::perception
