// Person detection by HOG on a real video (opencv-doc's vtest.avi, 768 x 576, pedestrians), per
// frame: over the whole frame, against over regions of interest round the people (here the
// regions come from a whole-frame pass on the same frame, each box grown by half), against one
// slice of the camera's sliced search (SlicedPersonSearch's four, taken in turn: what the camera
// worker spends a frame). Also BlazeFace on one head-sized crop. OpenCV on one thread, as the
// camera worker runs it.
//   build/host-release/tests/bench/vision_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "socnav/perception/sliced_person_search.hpp"
#include "socnav/perception/vision/blazeface_detector.hpp"
#include "socnav/perception/vision/hog_person_detector.hpp"

namespace {

namespace pv = socnav::perception::vision;
namespace pc = socnav::perception;

constexpr const char* kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

// Every 40th of the first 400 frames.
const std::vector<cv::Mat>& frames() {
  static std::vector<cv::Mat> f = [] {
    cv::setNumThreads(1);
    std::vector<cv::Mat> out;
    cv::VideoCapture video(kVideo);
    cv::Mat m;
    for (int i = 0; i < 400 && video.read(m); ++i) {
      if (i % 40 == 0) out.push_back(m.clone());
    }
    return out;
  }();
  return f;
}

void BM_HogFullFrame(benchmark::State& state) {
  if (frames().empty()) {
    state.SkipWithError("vtest.avi not found: install opencv-doc (toolchain/install-deps.sh)");
    return;
  }
  pv::HogPersonDetector hog;
  pv::PersonDetections found;
  std::size_t i = 0, people = 0, runs = 0;
  for (auto _ : state) {
    const cv::Mat& f = frames()[i++ % frames().size()];
    hog.detect(f, {0, 0, f.cols, f.rows}, found);
    people += found.size();
    ++runs;
  }
  state.counters["people_per_frame"] = static_cast<double>(people) / static_cast<double>(runs);
}
BENCHMARK(BM_HogFullFrame)->Unit(benchmark::kMillisecond);

void BM_HogRegions(benchmark::State& state) {
  if (frames().empty()) {
    state.SkipWithError("vtest.avi not found: install opencv-doc (toolchain/install-deps.sh)");
    return;
  }
  pv::HogPersonDetector hog;
  // The regions of each frame, from a whole-frame pass outside the timing.
  std::vector<std::vector<pc::PixelRect>> regions;
  pv::PersonDetections found;
  for (const cv::Mat& f : frames()) {
    hog.detect(f, {0, 0, f.cols, f.rows}, found);
    std::vector<pc::PixelRect> r;
    for (const pv::PersonDetection& d : found) {
      const int gx = d.box.width / 2, gy = d.box.height / 4;
      r.push_back({d.box.x - gx / 2, d.box.y - gy / 2, d.box.width + gx, d.box.height + gy});
    }
    regions.push_back(r);
  }
  std::size_t i = 0, people = 0, runs = 0, rois = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % frames().size();
    for (const pc::PixelRect& r : regions[k]) {
      hog.detect(frames()[k], r, found);
      people += found.size();
      ++rois;
    }
    ++runs;
  }
  state.counters["regions_per_frame"] = static_cast<double>(rois) / static_cast<double>(runs);
  state.counters["people_per_frame"] = static_cast<double>(people) / static_cast<double>(runs);
}
BENCHMARK(BM_HogRegions)->Unit(benchmark::kMillisecond);

void BM_HogOneSlice(benchmark::State& state) {
  if (frames().empty()) {
    state.SkipWithError("vtest.avi not found: install opencv-doc (toolchain/install-deps.sh)");
    return;
  }
  pv::HogPersonDetector hog;
  pv::PersonDetections found;
  const pc::SlicedPersonSearch search;  // its slices of the frame, at the Xtion's focal length
  std::size_t i = 0, people = 0, runs = 0;
  for (auto _ : state) {
    const cv::Mat& f = frames()[(i / 4) % frames().size()];
    const pc::PixelRect slice =
        search.slice(static_cast<std::uint32_t>(i % 4), f.cols, f.rows, 525.0f);
    hog.detect(f, slice, found);
    people += found.size();
    ++runs;
    ++i;
  }
  // Over four slices, a whole frame's people.
  state.counters["people_per_4_slices"] =
      4.0 * static_cast<double>(people) / static_cast<double>(runs);
}
BENCHMARK(BM_HogOneSlice)->Unit(benchmark::kMillisecond);

void BM_BlazeFaceCrop(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat portrait =
      cv::imread("/usr/share/doc/facedetect/examples/grace_hopper_512x512.jpg", cv::IMREAD_COLOR);
  auto detector = pv::BlazeFaceDetector::load(pv::kDefaultBlazeFaceModel);
  if (portrait.empty() || !detector) {
    state.SkipWithError("the portrait or the BlazeFace model is missing (install-deps.sh)");
    return;
  }
  pv::Faces faces;
  for (auto _ : state) detector.value()->detect(portrait, {130, 90, 270, 270}, faces);
  state.counters["faces"] = static_cast<double>(faces.size());
}
BENCHMARK(BM_BlazeFaceCrop)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
