// The learned face finder in the gaze stage's place: a real face found inside a head's box and
// judged through HeadGaze, a box with no face in it, and what BlazeFace makes of the simulator's
// rendered heads.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../perception/head_scene.hpp"
#include "socnav/perception/vision/blazeface_detector.hpp"
#include "socnav/perception/vision/detector_face_finder.hpp"

namespace socnav::perception::vision {
namespace {

constexpr const char* kPortrait = "/usr/share/doc/facedetect/examples/grace_hopper_512x512.jpg";

std::unique_ptr<DetectorFaceFinder> blazeface_finder(float min_score) {
  auto detector = BlazeFaceDetector::load(kDefaultBlazeFaceModel, min_score);
  EXPECT_TRUE(detector.ok()) << detector.error().message.c_str()
                             << " (toolchain/install-deps.sh installs the model)";
  if (!detector.ok()) return nullptr;
  return std::make_unique<DetectorFaceFinder>(std::move(detector.value()));
}

// The portrait as a camera frame (colour only, as the gaze code reads it): its top 480 rows, a
// camera frame's height.
std::unique_ptr<hal::RgbdFrame> portrait_frame() {
  const cv::Mat image = cv::imread(kPortrait, cv::IMREAD_COLOR);
  EXPECT_FALSE(image.empty()) << kPortrait << " is missing: run toolchain/install-deps.sh";
  auto frame = std::make_unique<hal::RgbdFrame>();
  if (image.empty()) return frame;
  const cv::Mat bgr = image(cv::Rect(0, 0, image.cols, hal::RgbdFrame::kMaxHeightPx));
  frame->intrinsics.width_px = static_cast<std::uint16_t>(bgr.cols);
  frame->intrinsics.height_px = static_cast<std::uint16_t>(bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, frame->rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return frame;
}

TEST(DetectorFaceFinder, FindsTheFaceInAHeadBoxAndTheGazeCodeJudgesEyeContact) {
  auto finder = blazeface_finder(BlazeFaceDetector::kDefaultMinScore);
  ASSERT_NE(finder, nullptr);
  const auto frame = portrait_frame();
  // Her head, crown to chin and ear to ear, as the depth would box it.
  const std::array<PersonBox, 2> boxes{PersonBox{{}, {150, 40, 230, 320}, 0.0f, 2.0f, 0},
                                       PersonBox{{}, {0, 380, 90, 120}, 0.0f, 2.0f, 1}};
  auto gaze = std::make_unique<HeadGaze>(CentreRectangle{}, finder.get());
  std::array<FaceGaze, 2> out{};
  gaze->estimate(*frame, boxes, out);
  ASSERT_TRUE(out[0].eyes_found);
  EXPECT_TRUE(out[0].face.has_eye_points);  // the face is BlazeFace's, not the head box
  EXPECT_NEAR(out[0].eyes.left_centre.x, 220.0f, 8.5f);
  EXPECT_NEAR(out[0].eyes.right_centre.x, 305.0f, 8.5f);
  EXPECT_EQ(out[0].p_gaze, 1.0);
  // The corner of her uniform holds no face: not looking, without searching for eyes.
  EXPECT_FALSE(out[1].eyes_found);
  EXPECT_EQ(out[1].p_gaze, 0.0);
  EXPECT_EQ(finder->failures(), 0u);
}

// Why the simulator keeps the head box as the face: BlazeFace finds the rendered faces, but at a
// score about its threshold (0.50 to 0.67 here), and its eye points miss the drawn irises by up to
// 8 px, which is most of an eye region at these sizes.
TEST(DetectorFaceFinder, FindsTheSimulatorsRenderedFacesNearItsThreshold) {
  auto finder = blazeface_finder(0.45f);
  ASSERT_NE(finder, nullptr);
  for (double d : {2.0, 2.5, 3.0, 3.5}) {
    test::Scene scene(d);
    const std::array<PersonProbe, 2> probes{scene.probe(0), scene.probe(1)};
    DepthPersonFinder people;
    DepthPersonFinder::Boxes boxes;
    people.find(scene.camera->latest(), 1.0f, probes, boxes);
    ASSERT_EQ(boxes.size(), 2u) << d << " m";
    for (const PersonBox& b : boxes) {
      FaceObservation face;
      ASSERT_TRUE(finder->find(scene.camera->latest(), b.head, face)) << d << " m";
      EXPECT_LT(face.score, 0.75f) << d << " m";
      EXPECT_GT(face.box.width, b.head.width / 2) << d << " m";
    }
  }
}

}  // namespace
}  // namespace socnav::perception::vision
