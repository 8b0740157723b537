#pragma once
// People by OpenCV's HOG descriptor with its default people SVM (Dalal & Triggs 2005): no model
// file to install. Over a whole 640 x 480 frame it costs tens of milliseconds, more than the
// persons stage's budget, so it runs on regions of interest (round the laser's people, or round
// where it found people before), each scaled so that a person in it is about the detector's 64 x
// 128 window; a whole-frame pass can be spread over several cycles by the caller.
#include <opencv2/objdetect.hpp>
#include <vector>

#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/grey_image.hpp"

namespace socnav::perception::vision {

struct PersonDetection {
  PixelRect box;
  float score = 0.0f;  // the SVM's margin
};

inline constexpr std::size_t kMaxPersonDetections = 16;
using PersonDetections = hal::StaticVector<PersonDetection, kMaxPersonDetections>;

// The one interface of the person detectors (HOG here, YOLO beside it).
class PersonDetector {
 public:
  virtual ~PersonDetector() = default;
  // People inside `roi` of the BGR image (the whole image when roi covers it). False on an
  // OpenCV error (kept in last_error()).
  virtual bool detect(const cv::Mat& bgr, const PixelRect& roi, PersonDetections& out) = 0;
  virtual const char* name() const = 0;
  virtual const char* last_error() const = 0;
};

class HogPersonDetector final : public PersonDetector {
 public:
  HogPersonDetector();
  bool detect(const cv::Mat& bgr, const PixelRect& roi, PersonDetections& out) override;
  const char* name() const override { return "hog"; }
  const char* last_error() const override { return error_; }

 private:
  cv::HOGDescriptor hog_;
  cv::Mat grey_;
  std::vector<cv::Rect> found_;
  std::vector<double> weights_;
  const char* error_ = "";
};

}  // namespace socnav::perception::vision
