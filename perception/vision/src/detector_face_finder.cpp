// Built with exceptions: cv::cvtColor reports a bad image by throwing.
#include "socnav/perception/vision/detector_face_finder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "socnav/perception/vision/frame_image.hpp"

namespace socnav::perception::vision {

DetectorFaceFinder::DetectorFaceFinder(std::unique_ptr<FaceDetector> detector, float margin)
    : detector_(std::move(detector)), margin_(margin), bgr_(make_frame_buffer()) {}

bool DetectorFaceFinder::find(const hal::RgbdFrame& frame, const PixelRect& head,
                              FaceObservation& face) {
  if (head.empty()) return false;
  // The square searched: the head's larger side plus the margin all round, on the head's centre.
  const float cx = static_cast<float>(head.x) + 0.5f * static_cast<float>(head.width);
  const float cy = static_cast<float>(head.y) + 0.5f * static_cast<float>(head.height);
  const int side = static_cast<int>(
      std::lround(static_cast<float>(std::max(head.width, head.height)) * (1.0f + 2.0f * margin_)));
  const PixelRect square{static_cast<int>(std::lround(cx - 0.5f * side)),
                         static_cast<int>(std::lround(cy - 0.5f * side)), side, side};
  try {
    // Outside the frame the detector sees black, as it does past its own input's edge.
    const cv::Mat bgr =
        bgr_region(frame, cv::Rect(square.x, square.y, square.width, square.height), bgr_);
    if (bgr.empty()) return false;
    if (!detector_->detect(bgr, square, faces_)) {
      ++failures_;
      return false;
    }
  } catch (const cv::Exception&) {
    ++failures_;
    return false;
  }
  float best = std::numeric_limits<float>::max();
  for (const FaceObservation& f : faces_) {
    const float fx = static_cast<float>(f.box.x) + 0.5f * static_cast<float>(f.box.width);
    const float fy = static_cast<float>(f.box.y) + 0.5f * static_cast<float>(f.box.height);
    const float d = std::hypot(fx - cx, fy - cy);
    if (d < best) {
      best = d;
      face = f;
    }
  }
  return best < std::numeric_limits<float>::max();
}

}  // namespace socnav::perception::vision
