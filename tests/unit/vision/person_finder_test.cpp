// The person detectors as the camera's own search: HOG finds the pedestrians of a real video in
// a frame's slices, and finds no one in the simulator's rendered frames (why simulation lets the
// camera model stand in for it).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../perception/head_scene.hpp"
#include "socnav/perception/sliced_person_search.hpp"
#include "socnav/perception/vision/detector_person_finder.hpp"

namespace socnav::perception::vision {
namespace {

constexpr const char* kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

// Frame `index` of the video, its top-left 640 x 480 (a camera frame's size), as the frame's RGB.
std::unique_ptr<hal::RgbdFrame> video_frame(int index) {
  auto frame = std::make_unique<hal::RgbdFrame>();
  cv::VideoCapture video(kVideo);
  EXPECT_TRUE(video.isOpened()) << kVideo << " is missing: run toolchain/install-deps.sh";
  cv::Mat bgr;
  for (int i = 0; i <= index && video.read(bgr); ++i) {
  }
  if (bgr.empty()) return frame;
  frame->intrinsics.width_px = hal::RgbdFrame::kMaxWidthPx;
  frame->intrinsics.height_px = hal::RgbdFrame::kMaxHeightPx;
  frame->intrinsics.fx_px = frame->intrinsics.fy_px = 525.0f;
  cv::Mat rgb(frame->intrinsics.height_px, frame->intrinsics.width_px, CV_8UC3, frame->rgb.data());
  cv::cvtColor(bgr(cv::Rect(0, 0, rgb.cols, rgb.rows)), rgb, cv::COLOR_BGR2RGB);
  return frame;
}

TEST(DetectorPersonFinder, HogFindsThePedestriansOfARealVideoSliceBySlice) {
  const auto frame = video_frame(100);
  ASSERT_GT(frame->intrinsics.width_px, 0);
  DetectorPersonFinder hog(std::make_unique<HogPersonDetector>());
  ImagePeople whole;
  ASSERT_TRUE(hog.find(*frame, {0, 0, 640, 480}, whole));
  EXPECT_GE(whole.size(), 2u);
  // The four slices together find about the people the whole frame does.
  const SlicedPersonSearch search;
  std::size_t in_slices = 0;
  for (std::uint32_t k = 0; k < 4; ++k) {
    ImagePeople found;
    ASSERT_TRUE(hog.find(*frame, search.slice(k, 640, 480, 525.0f), found));
    in_slices += found.size();
  }
  EXPECT_GE(in_slices, whole.size() - 1);
  for (const PixelRect& b : whole) {
    EXPECT_GT(b.height, b.width);  // upright people
  }
}

TEST(DetectorPersonFinder, HogFindsNoOneInTheRenderedFrames) {
  DetectorPersonFinder hog(std::make_unique<HogPersonDetector>());
  std::size_t found_total = 0;
  for (double d : {2.5, 3.5, 5.0}) {
    test::Scene scene(d);
    ImagePeople found;
    ASSERT_TRUE(hog.find(scene.camera->latest(), {0, 0, 640, 480}, found));
    found_total += found.size();
  }
  EXPECT_EQ(found_total, 0u);
}

}  // namespace
}  // namespace socnav::perception::vision
