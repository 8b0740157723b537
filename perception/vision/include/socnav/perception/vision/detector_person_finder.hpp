#pragma once
// A person detector (HOG, YOLO) as the camera path's search for people by their look: the
// searched region of the frame's colour, in BGR, through the detector. It runs on the camera
// worker's thread: both detectors allocate on every call.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "socnav/perception/image_person_finder.hpp"
#include "socnav/perception/vision/hog_person_detector.hpp"

namespace socnav::perception::vision {

class DetectorPersonFinder final : public ImagePersonFinder {
 public:
  explicit DetectorPersonFinder(std::unique_ptr<PersonDetector> detector);

  bool find(const hal::RgbdFrame& frame, const PixelRect& region, ImagePeople& out) override;
  const char* name() const override { return detector_->name(); }
  const PersonDetector& detector() const { return *detector_; }

 private:
  std::unique_ptr<PersonDetector> detector_;
  cv::Mat bgr_;
  PersonDetections detections_;
};

}  // namespace socnav::perception::vision
