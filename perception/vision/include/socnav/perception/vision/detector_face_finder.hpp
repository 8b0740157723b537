#pragma once
// A face detector as the gaze stage's face finder: the face inside a head's box from depth. The
// head is searched with a margin round it (BlazeFace learnt faces with some context), in a BGR
// copy of that square alone, and the face nearest the head's centre is the head's face. It runs
// on the camera worker's thread: cv::dnn allocates on every call.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "socnav/perception/head_gaze.hpp"
#include "socnav/perception/vision/face_detector.hpp"

namespace socnav::perception::vision {

class DetectorFaceFinder final : public FaceFinder {
 public:
  // `margin`: the share of the head box's larger side searched round it on every side.
  explicit DetectorFaceFinder(std::unique_ptr<FaceDetector> detector, float margin = 0.25f);

  bool find(const hal::RgbdFrame& frame, const PixelRect& head, FaceObservation& face) override;
  const char* name() const override { return detector_->name(); }
  // Heads the detector failed on (its last_error() says why); a failed head has no face.
  std::uint64_t failures() const { return failures_; }
  const FaceDetector& detector() const { return *detector_; }

 private:
  std::unique_ptr<FaceDetector> detector_;
  float margin_;
  cv::Mat bgr_;  // the frame's size; only the searched squares are ever filled
  Faces faces_;
  std::uint64_t failures_ = 0;
};

}  // namespace socnav::perception::vision
