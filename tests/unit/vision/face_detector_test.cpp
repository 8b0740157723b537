#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

#include "socnav/hal/alloc_counter.hpp"
#include "socnav/perception/face_gaze.hpp"
#include "socnav/perception/vision/blazeface_detector.hpp"
#include "socnav/perception/vision/haar_face_detector.hpp"
#include "socnav/perception/vision/tiled_face_search.hpp"
#include "socnav/perception/vision/yolo_person_detector.hpp"

namespace socnav::perception::vision {
namespace {

// A real portrait from Debian's facedetect package (toolchain/install-deps.sh installs it): Grace
// Hopper, 512 x 512, looking into the camera. Her pupils, read off the image by eye, are near
// (220, 176) and (305, 172).
constexpr const char* kPortrait = "/usr/share/doc/facedetect/examples/grace_hopper_512x512.jpg";
constexpr PixelPoint kLeftPupil{220.0f, 176.0f};
constexpr PixelPoint kRightPupil{305.0f, 172.0f};

cv::Mat portrait() {
  cv::Mat m = cv::imread(kPortrait, cv::IMREAD_COLOR);
  EXPECT_FALSE(m.empty()) << kPortrait << " is missing: run toolchain/install-deps.sh";
  return m;
}

double distance(PixelPoint a, PixelPoint b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

void expect_eye_contact(FaceDetector& detector, const cv::Mat& bgr, const Faces& faces) {
  ASSERT_EQ(faces.size(), 1u) << detector.name();
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  FaceGazeEstimator estimator;
  const FaceGaze g = estimator.estimate(grey_view(grey), faces[0]);
  ASSERT_TRUE(g.eyes_found);
  // Within a tenth of the distance between the eyes (85 px): e <= 0.1, inside the iris.
  EXPECT_LT(distance(g.eyes.left_centre, kLeftPupil), 8.5) << detector.name();
  EXPECT_LT(distance(g.eyes.right_centre, kRightPupil), 8.5) << detector.name();
  EXPECT_EQ(g.p_gaze, 1.0) << detector.name();
}

TEST(BlazeFaceDetector, FindsTheFaceAndEyesOfARealPortrait) {
  const cv::Mat bgr = portrait();
  auto detector = BlazeFaceDetector::load(kDefaultBlazeFaceModel);
  ASSERT_TRUE(detector.ok()) << detector.error().message.c_str()
                             << " (toolchain/install-deps.sh installs the model)";
  Faces faces;
  ASSERT_TRUE(detector.value()->detect(bgr, {0, 0, bgr.cols, bgr.rows}, faces));
  expect_eye_contact(*detector.value(), bgr, faces);
  // Its eye points land on the eyes.
  EXPECT_LT(distance(faces[0].left_eye_point, kLeftPupil), 15.0);
  EXPECT_LT(distance(faces[0].right_eye_point, kRightPupil), 15.0);
}

TEST(BlazeFaceDetector, FindsTheSameFaceInTilesOnce) {
  const cv::Mat bgr = portrait();
  auto detector = BlazeFaceDetector::load(kDefaultBlazeFaceModel);
  ASSERT_TRUE(detector.ok());
  TiledFaceSearch search;
  Faces faces;
  ASSERT_TRUE(search.search_all(*detector.value(), bgr, faces));
  EXPECT_GT(search.tile_count(), 1u);
  expect_eye_contact(*detector.value(), bgr, faces);
}

TEST(BlazeFaceDetector, FindsNoFaceInABlankImage) {
  auto detector = BlazeFaceDetector::load(kDefaultBlazeFaceModel);
  ASSERT_TRUE(detector.ok());
  Faces faces;
  const cv::Mat grey_wall(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  ASSERT_TRUE(detector.value()->detect(grey_wall, {0, 0, 640, 480}, faces));
  EXPECT_TRUE(faces.empty());
  // A region wholly outside the image is black input, not a read past the image.
  ASSERT_TRUE(detector.value()->detect(grey_wall, {2000, 2000, 100, 100}, faces));
  EXPECT_TRUE(faces.empty());
}

TEST(BlazeFaceDetector, RefusesAMissingOrWrongModel) {
  auto missing = BlazeFaceDetector::load("/nonexistent/model.onnx");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(std::string(missing.error().message.c_str()).find("/nonexistent/model.onnx"),
            std::string::npos);
  const std::string junk = testing::TempDir() + "junk.onnx";
  std::ofstream(junk) << "not a network";
  EXPECT_FALSE(BlazeFaceDetector::load(junk.c_str()).ok());
}

TEST(HaarFaceDetector, FindsTheFaceAndEyesOfARealPortrait) {
  const cv::Mat bgr = portrait();
  auto detector = HaarFaceDetector::load(kDefaultFaceCascade);
  ASSERT_TRUE(detector.ok()) << detector.error().message.c_str();
  Faces faces;
  ASSERT_TRUE(detector.value()->detect(bgr, {0, 0, bgr.cols, bgr.rows}, faces));
  expect_eye_contact(*detector.value(), bgr, faces);
}

TEST(HaarFaceDetector, RefusesAMissingCascade) {
  auto missing = HaarFaceDetector::load("/nonexistent/cascade.xml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, hal::ErrorCode::kNotFound);
}

TEST(TiledFaceSearch, CoversTheFrameAtThreeScales) {
  TiledFaceSearch search;
  search.plan(640, 480);
  // The frame, 240 px tiles every 120 px (5 x 3), 120 px tiles every 60 px (10 x 7).
  EXPECT_EQ(search.tile_count(), 1u + 15u + 70u);
  for (std::size_t i = 0; i < search.tile_count(); ++i) {
    const PixelRect& t = search.tile(i);
    EXPECT_GE(t.x, 0);
    EXPECT_GE(t.y, 0);
    EXPECT_LE(t.x + t.width, 640);
    EXPECT_LE(t.y + t.height, 480);
  }
  EXPECT_EQ(search.tiles_left_out(), 0u);
  search.plan(4000, 400);  // a panorama: more tiles than fit, the rest counted, not searched
  EXPECT_EQ(search.tile_count(), TiledFaceSearch::kMaxTiles);
  EXPECT_GT(search.tiles_left_out(), 0u);
  search.plan(0, 0);
  EXPECT_EQ(search.tile_count(), 0u);
}

TEST(TiledFaceSearch, KeepsOneFaceOfOverlappingBoxes) {
  Faces faces;
  FaceObservation a;
  a.box = {100, 100, 200, 200};
  a.score = 0.9f;
  merge_face(a, faces);
  FaceObservation inside = a;  // part of the same face, seen in a tile
  inside.box = {200, 120, 90, 90};
  inside.score = 0.7f;
  merge_face(inside, faces);
  FaceObservation elsewhere = a;
  elsewhere.box = {400, 100, 80, 80};
  merge_face(elsewhere, faces);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].box.width, 200);
}

}  // namespace
}  // namespace socnav::perception::vision

namespace socnav::perception::vision {
namespace {

// What an OpenCV stage costs the heap a call, after its first: cv::dnn allocates inside its
// forward pass whatever buffers it was given (about a thousand blocks for BlazeFace), the
// cascade a few dozen. Not zero, so they stay out of the loop's zero-heap stages; but steady
// (nothing that grows with the run) and bounded, which this holds them to.
std::uint64_t allocations_of(FaceDetector& detector, const cv::Mat& bgr, const PixelRect& roi) {
  Faces faces;
  hal::alloc::Scope scope;
  EXPECT_TRUE(detector.detect(bgr, roi, faces));
  return scope.allocations();
}

TEST(VisionHeap, EachFaceDetectorAllocatesTheSameBoundedAmountACall) {
  const cv::Mat bgr = portrait();
  auto blazeface = BlazeFaceDetector::load(kDefaultBlazeFaceModel);
  auto haar = HaarFaceDetector::load(kDefaultFaceCascade);
  ASSERT_TRUE(blazeface.ok());
  ASSERT_TRUE(haar.ok());
  const PixelRect head{130, 90, 270, 270};
  for (FaceDetector* d : {static_cast<FaceDetector*>(blazeface.value().get()),
                          static_cast<FaceDetector*>(haar.value().get())}) {
    (void)allocations_of(*d, bgr, head);  // the first call sizes its buffers
    const std::uint64_t second = allocations_of(*d, bgr, head);
    const std::uint64_t third = allocations_of(*d, bgr, head);
    std::printf("%s: %llu heap allocations a call\n", d->name(),
                static_cast<unsigned long long>(second));
    if (!hal::alloc::counts_malloc()) continue;  // under a sanitizer only operator new is seen
    // OpenCV's worker threads make it differ by a block or two from call to call, not grow.
    EXPECT_LE(third, second + second / 20 + 2) << d->name();
    EXPECT_LE(second, d->wants_crops() ? 1500u : 100u) << d->name();
  }
}

}  // namespace
}  // namespace socnav::perception::vision

namespace socnav::perception::vision {
namespace {

// No YOLO weights can be downloaded here, so the test builds a network of its own in Darknet's
// format: an 8 x 8 input, one 1 x 1 convolution (3 anchors x (4 + 1 + 1 class)) and a [yolo]
// layer. All weights are zero except that objectness follows the red channel (20 x red - 10), and
// the one class's logit is +5: a single white pixel at column 5, row 2 is a person there, with
// the first anchor's 2 px box. Loaded by cv::dnn's Darknet reader and decoded by the detector.
std::pair<std::string, std::string> tiny_darknet_network() {
  const std::string cfg = testing::TempDir() + "tiny_yolo.cfg";
  const std::string weights = testing::TempDir() + "tiny_yolo.weights";
  std::ofstream(cfg)
      << "[net]\nwidth=8\nheight=8\nchannels=3\n\n"
         "[convolutional]\nfilters=18\nsize=1\nstride=1\npad=0\nactivation=linear\n\n"
         "[yolo]\nmask=0,1,2\nanchors=2,2, 4,4, 6,6\nclasses=1\nnum=3\n";
  std::ofstream w(weights, std::ios::binary);
  const std::int32_t header[3] = {0, 2, 0};  // major, minor, revision
  const std::uint64_t seen = 0;              // 64 bits from version 0.2 on
  w.write(reinterpret_cast<const char*>(header), sizeof header);
  w.write(reinterpret_cast<const char*>(&seen), sizeof seen);
  std::array<float, 18> biases{};
  biases.fill(-10.0f);  // anchors 1 and 2: nothing
  for (int i = 0; i < 4; ++i) biases[static_cast<std::size_t>(i)] = 0.0f;  // x, y, w, h
  biases[4] = -10.0f;                                                      // objectness
  biases[5] = 5.0f;                                                        // person
  std::array<float, 18 * 3> kernel{};
  kernel[4 * 3 + 0] = 20.0f;  // objectness from the first (red, after the swap) channel
  w.write(reinterpret_cast<const char*>(biases.data()), sizeof biases);
  w.write(reinterpret_cast<const char*>(kernel.data()), sizeof kernel);
  return {cfg, weights};
}

TEST(YoloPersonDetector, DecodesAGeneratedDarknetNetwork) {
  const auto [cfg, weights] = tiny_darknet_network();
  YoloConfig config;
  config.model = cfg.c_str();
  config.weights = weights.c_str();
  config.input_px = 8;
  config.classes = 1;
  auto detector = YoloPersonDetector::load(config);
  ASSERT_TRUE(detector.ok()) << detector.error().message.c_str();
  cv::Mat image(8, 8, CV_8UC3, cv::Scalar::all(0));
  image.at<cv::Vec3b>(2, 5) = cv::Vec3b(255, 255, 255);
  PersonDetections people;
  ASSERT_TRUE(detector.value()->detect(image, {0, 0, 8, 8}, people));
  ASSERT_EQ(people.size(), 1u);
  // Centre (5.5, 2.5) px: the cell's middle; the first anchor's 2 x 2 px.
  EXPECT_EQ(people[0].box.x, 5);  // lround(5.5 - 1): halves round away from zero
  EXPECT_EQ(people[0].box.y, 2);  // lround(2.5 - 1)
  EXPECT_EQ(people[0].box.width, 2);
  EXPECT_EQ(people[0].box.height, 2);
  // sigmoid(10) x sigmoid(5), as cv::dnn multiplies objectness in.
  EXPECT_NEAR(people[0].score, 1.0 / (1.0 + std::exp(-10.0)) / (1.0 + std::exp(-5.0)), 1e-4);
  // Nothing where nothing is.
  ASSERT_TRUE(
      detector.value()->detect(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0)), {0, 0, 8, 8}, people));
  EXPECT_TRUE(people.empty());
}

// The protobuf wire format, as much of it as an ONNX file needs: varints, length-delimited
// fields (strings, bytes, nested messages), packed int64s.
struct Proto {
  std::string bytes;
  Proto& varint(std::uint64_t v) {
    for (; v >= 0x80; v >>= 7) bytes.push_back(static_cast<char>((v & 0x7f) | 0x80));
    bytes.push_back(static_cast<char>(v));
    return *this;
  }
  Proto& integer(int field, std::int64_t v) {
    return varint(static_cast<std::uint64_t>(field) << 3).varint(static_cast<std::uint64_t>(v));
  }
  Proto& text(int field, const std::string& v) {
    varint((static_cast<std::uint64_t>(field) << 3) | 2).varint(v.size());
    bytes += v;
    return *this;
  }
  Proto& message(int field, const Proto& m) { return text(field, m.bytes); }
};

// A tensor type of `dims` (elem_type 1: float).
Proto tensor_value(const std::string& name, std::initializer_list<std::int64_t> dims) {
  Proto shape;
  for (std::int64_t d : dims) shape.message(1, Proto().integer(1, d));
  const Proto tensor = Proto().integer(1, 1).message(2, shape);
  return Proto().text(1, name).message(2, Proto().message(1, tensor));
}

Proto initializer(const std::string& name, std::initializer_list<std::int64_t> dims, int type,
                  const void* data, std::size_t size) {
  Proto t;
  for (std::int64_t d : dims) t.integer(1, d);
  t.integer(2, type).text(8, name).text(9, std::string(static_cast<const char*>(data), size));
  return t;
}

Proto ints_attribute(const std::string& name, std::initializer_list<std::int64_t> values) {
  Proto a;
  a.text(1, name);
  for (std::int64_t v : values) a.integer(8, v);
  return a.integer(20, 7);  // INTS
}

// The same trick in ONNX, written out by the test: an 8 x 8 input, one 8 x 8 convolution to two
// rows of (x, y, w, h, objectness, person, other) as an export gives them (input pixels, scores
// already squashed), reshaped to [1, 2, 7]. Row 0: a 2 x 2 px box at (5.5, 2.5), objectness 0.9
// times the red at column 5, row 2, person 0.8. Row 1: objectness 0.9, but the other class.
std::string tiny_onnx_network() {
  constexpr int kRows = 2, kValues = 7, kChannels = kRows * kValues;
  std::array<float, kChannels * 3 * 8 * 8> weights{};
  weights[((4 * 3 + 0) * 8 + 2) * 8 + 5] = 0.9f;  // row 0's objectness from red at (5, 2)
  const std::array<float, kChannels> bias{5.5f, 2.5f, 2.0f, 2.0f, 0.0f, 0.8f, 0.0f,
                                          5.5f, 2.5f, 2.0f, 2.0f, 0.9f, 0.0f, 0.9f};
  const std::array<std::int64_t, 3> shape{1, kRows, kValues};
  Proto graph;
  graph
      .message(1, Proto()
                      .text(1, "images")
                      .text(1, "W")
                      .text(1, "B")
                      .text(2, "conv")
                      .text(3, "conv")
                      .text(4, "Conv")
                      .message(5, ints_attribute("kernel_shape", {8, 8}))
                      .message(5, ints_attribute("strides", {8, 8})))
      .message(1, Proto()
                      .text(1, "conv")
                      .text(1, "shape")
                      .text(2, "output")
                      .text(3, "reshape")
                      .text(4, "Reshape"))
      .text(2, "tiny_yolo")
      .message(5, initializer("W", {kChannels, 3, 8, 8}, 1, weights.data(), sizeof weights))
      .message(5, initializer("B", {kChannels}, 1, bias.data(), sizeof bias))
      .message(5, initializer("shape", {3}, 7, shape.data(), sizeof shape))
      .message(11, tensor_value("images", {1, 3, 8, 8}))
      .message(12, tensor_value("output", {1, kRows, kValues}));
  Proto model;
  model.integer(1, 7).text(2, "socnav-test").message(7, graph).message(8, Proto().integer(2, 11));
  const std::string path = testing::TempDir() + "tiny_yolo.onnx";
  std::ofstream(path, std::ios::binary) << model.bytes;
  return path;
}

TEST(YoloPersonDetector, DecodesAGeneratedOnnxNetwork) {
  const std::string model = tiny_onnx_network();
  YoloConfig config;
  config.model = model.c_str();
  config.input_px = 8;
  config.classes = 2;
  auto detector = YoloPersonDetector::load(config);
  ASSERT_TRUE(detector.ok()) << detector.error().message.c_str();
  cv::Mat image(8, 8, CV_8UC3, cv::Scalar::all(0));
  image.at<cv::Vec3b>(2, 5) = cv::Vec3b(0, 0, 255);  // red, in BGR
  PersonDetections people;
  ASSERT_TRUE(detector.value()->detect(image, {0, 0, 8, 8}, people));
  ASSERT_EQ(people.size(), 1u);  // the other class's row is no person
  EXPECT_EQ(people[0].box.x, 5);
  EXPECT_EQ(people[0].box.y, 2);
  EXPECT_EQ(people[0].box.width, 2);
  EXPECT_EQ(people[0].box.height, 2);
  EXPECT_NEAR(people[0].score, 0.9 * 0.8, 1e-4);  // objectness times the person's score
  // A blue pixel there: no objectness, no person.
  image.at<cv::Vec3b>(2, 5) = cv::Vec3b(255, 0, 0);
  ASSERT_TRUE(detector.value()->detect(image, {0, 0, 8, 8}, people));
  EXPECT_TRUE(people.empty());
}

TEST(YoloPersonDetector, RefusesAMissingOrBrokenModel) {
  YoloConfig missing;
  missing.model = "/nonexistent/yolo.cfg";
  missing.weights = "/nonexistent/yolo.weights";
  EXPECT_FALSE(YoloPersonDetector::load(missing).ok());
  const std::string junk = testing::TempDir() + "junk_yolo.onnx";
  std::ofstream(junk) << "not a network";
  YoloConfig broken;
  broken.model = junk.c_str();
  EXPECT_FALSE(YoloPersonDetector::load(broken).ok());
}

}  // namespace
}  // namespace socnav::perception::vision
