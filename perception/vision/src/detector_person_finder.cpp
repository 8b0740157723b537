// Built with exceptions: cv::cvtColor reports a bad image by throwing.
#include "socnav/perception/vision/detector_person_finder.hpp"

#include "socnav/perception/vision/frame_image.hpp"

namespace socnav::perception::vision {

DetectorPersonFinder::DetectorPersonFinder(std::unique_ptr<PersonDetector> detector)
    : detector_(std::move(detector)), bgr_(make_frame_buffer()) {}

bool DetectorPersonFinder::find(const hal::RgbdFrame& frame, const PixelRect& region,
                                ImagePeople& out) {
  out.clear();
  try {
    const cv::Mat bgr =
        bgr_region(frame, cv::Rect(region.x, region.y, region.width, region.height), bgr_);
    if (bgr.empty()) return true;  // the region misses the frame: no one there
    if (!detector_->detect(bgr, region, detections_)) return false;
  } catch (const cv::Exception&) {
    return false;
  }
  for (const PersonDetection& d : detections_) {
    if (!out.try_push_back(d.box)) break;
  }
  return true;
}

}  // namespace socnav::perception::vision
