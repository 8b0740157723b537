#pragma once
// People by a YOLO network through cv::dnn, when the user gives one: Darknet (cfg and weights:
// Debian's darknet package ships yolov3-tiny.cfg, with no weights) or ONNX. The image (or a
// region of it) is scaled to the network's square input, RGB in [0, 1]; every output layer's rows
// go through YoloDecoder (objectness times the person score, threshold, NMS).
#include <memory>
#include <opencv2/dnn.hpp>
#include <vector>

#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/perception/vision/hog_person_detector.hpp"
#include "socnav/perception/yolo_decoder.hpp"

namespace socnav::perception::vision {

struct YoloConfig {
  const char* model = "";    // .cfg (with `weights`) or .onnx
  const char* weights = "";  // Darknet weights; empty for ONNX
  int input_px = 416;        // the network's square input
  std::size_t classes = 80;  // COCO
  std::size_t person_class = 0;
  float min_score = 0.5f;
  float nms_iou = 0.45f;
};

class YoloPersonDetector final : public PersonDetector {
 public:
  static hal::Result<std::unique_ptr<YoloPersonDetector>> load(const YoloConfig& config);
  // People inside `roi` of the BGR image, in its pixels. False on an OpenCV error.
  bool detect(const cv::Mat& bgr, const PixelRect& roi, PersonDetections& out) override;
  const char* name() const override { return "yolo"; }
  const char* last_error() const override { return error_.c_str(); }

 private:
  YoloPersonDetector() = default;
  YoloConfig config_;
  YoloLayout layout_;
  cv::dnn::Net net_;
  std::vector<cv::String> output_names_;
  std::vector<cv::Mat> outputs_;
  cv::Mat blob_;
  YoloDecoder decoder_;
  YoloDecoder::People people_;
  hal::FixedString<256> error_;
};

}  // namespace socnav::perception::vision
