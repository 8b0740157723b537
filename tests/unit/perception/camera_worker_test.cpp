// The camera worker: judging on a thread of its own gives what judging inline gives, the loop's
// side of it never allocates, a finder that allocates is charged to the worker's thread, and the
// camera's own search adds the people the laser did not hand over, once each.
#include "socnav/perception/camera_worker.hpp"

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

// Stands for a person detector: the bodies of the frame's people, as found where the laser
// pointed (so that the search is tested, not a detector).
class BodiesFinder final : public ImagePersonFinder {
 public:
  explicit BodiesFinder(const DepthPersonFinder::Boxes& bodies) : bodies_(bodies) {}
  bool find(const hal::RgbdFrame&, const PixelRect& region, ImagePeople& out) override {
    out.clear();
    ++calls;
    for (const PersonBox& b : bodies_) {
      const float middle = static_cast<float>(b.body.x) + 0.5f * static_cast<float>(b.body.width);
      if (region.contains(middle, static_cast<float>(region.y))) (void)out.try_push_back(b.body);
    }
    return true;
  }
  const char* name() const override { return "bodies"; }
  int calls = 0;

 private:
  const DepthPersonFinder::Boxes& bodies_;
};

CameraWorkerSetup setup(CameraWorkerMode mode, FaceFinder* faces,
                        ImagePersonFinder* people = nullptr) {
  CameraWorkerSetup s;
  s.mode = mode;
  s.face_finder = faces;
  s.people = people;
  return s;
}

// Waits (a bounded while, generous for an emulated CPU under load) for the worker's judgement.
const CameraJudgement* wait_for_judgement(CameraWorker& worker) {
  for (int i = 0; i < 10000; ++i) {
    if (const CameraJudgement* j = worker.take()) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return nullptr;
}

TEST(CameraWorker, JudgesOnItsThreadWhatItJudgesInline) {
  const Frame frame;
  ASSERT_EQ(frame.boxes.size(), 2u);
  AllocatingFinder finder;
  auto inline_worker = std::make_unique<CameraWorker>();
  inline_worker->start(setup(CameraWorkerMode::kInline, &finder));
  inline_worker->submit(frame.rgbd(), frame.boxes.span());
  const CameraJudgement* inline_judgement = inline_worker->take();
  ASSERT_NE(inline_judgement, nullptr);
  EXPECT_EQ(inline_worker->take(), nullptr);  // taken once

  auto worker = std::make_unique<CameraWorker>();
  worker->start(setup(CameraWorkerMode::kThread, &finder));
  std::uint64_t loop_allocations = 0;
  {
    const hal::alloc::Scope heap;
    worker->submit(frame.rgbd(), frame.boxes.span());
    loop_allocations = heap.allocations();
  }
  const CameraJudgement* j = wait_for_judgement(*worker);
  ASSERT_NE(j, nullptr) << "no judgement within 10 s";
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
  EXPECT_GE(j->cpu_ns, 0);  // a coarse thread clock (qemu's) may read a short judging as 0
  EXPECT_EQ(worker->submitted(), 1u);
  EXPECT_EQ(worker->judged(), 1u);
  worker->stop();
  EXPECT_EQ(worker->mode(), CameraWorkerMode::kThread);
}

TEST(CameraWorker, TakingNeverAllocatesAndAStoppedWorkerJudgesInline) {
  const Frame frame;
  AllocatingFinder finder;
  auto worker = std::make_unique<CameraWorker>();
  worker->start(setup(CameraWorkerMode::kThread, &finder));
  std::uint64_t allocations = 0;
  for (int i = 0; i < 50; ++i) {
    const hal::alloc::Scope heap;
    worker->submit(frame.rgbd(), frame.boxes.span());
    (void)worker->take();
    allocations += heap.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  // Everything handed over is judged or superseded by a newer frame.
  for (int i = 0; i < 10000 && worker->judged() + worker->superseded() < 50; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(worker->judged() + worker->superseded(), 50u);
  worker->stop();
  (void)worker->take();
  // Without its thread the worker judges at once.
  worker->submit(frame.rgbd(), frame.boxes.span());
  EXPECT_NE(worker->take(), nullptr);
}

TEST(CameraWorker, TheSearchAddsThePeopleTheLaserMissedOnce) {
  const Frame frame;
  ASSERT_EQ(frame.boxes.size(), 2u);
  BodiesFinder bodies(frame.boxes);
  auto worker = std::make_unique<CameraWorker>();
  CameraWorkerSetup s = setup(CameraWorkerMode::kInline, nullptr, &bodies);
  s.search.slices = 1;  // the whole frame each time
  worker->start(s);
  // The laser handed over only the first person: the search finds both, and adds the second.
  worker->submit(frame.rgbd(), std::span(frame.boxes).first(1));
  const CameraJudgement* j = worker->take();
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(bodies.calls, 1);
  EXPECT_EQ(j->laser_boxes, 1u);
  ASSERT_EQ(j->boxes.size(), 2u);
  EXPECT_EQ(j->boxes[0].probe, frame.boxes[0].probe);
  EXPECT_NEAR(j->boxes[1].bearing_rad, frame.boxes[1].bearing_rad, 0.02f);
  EXPECT_NEAR(j->boxes[1].range_m, frame.boxes[1].range_m, 0.1f);
  EXPECT_FALSE(j->boxes[1].head.empty());  // its head found in depth, to be judged
  EXPECT_EQ(j->slices_searched, 1u);
  // With both handed over, the search adds no one.
  worker->submit(frame.rgbd(), frame.boxes.span());
  j = worker->take();
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->boxes.size(), 2u);
  EXPECT_EQ(j->laser_boxes, 2u);
  EXPECT_EQ(j->people_over_capacity, 0u);
  // A frame's list already full from the laser: the person the search adds is counted, not held.
  DepthPersonFinder::Boxes full;
  while (full.try_push_back(frame.boxes[0])) {
  }
  worker->submit(frame.rgbd(), full.span());
  j = worker->take();
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->boxes.size(), full.capacity());
  EXPECT_EQ(j->people_over_capacity, 1u);
}

}  // namespace
}  // namespace socnav::perception
