// Built with exceptions: cv::cvtColor reports a bad image by throwing, and the callers catch it.
#include "socnav/perception/vision/frame_image.hpp"

#include <opencv2/imgproc.hpp>

namespace socnav::perception::vision {

cv::Mat make_frame_buffer() {
  return cv::Mat(hal::RgbdFrame::kMaxHeightPx, hal::RgbdFrame::kMaxWidthPx, CV_8UC3);
}

cv::Mat bgr_region(const hal::RgbdFrame& frame, const cv::Rect& region, cv::Mat& buffer) {
  const int w = frame.intrinsics.width_px, h = frame.intrinsics.height_px;
  const cv::Rect inside = region & cv::Rect(0, 0, w, h);
  if (w <= 0 || h <= 0 || w > buffer.cols || h > buffer.rows || inside.empty()) return {};
  // The frame's RGB, read in place (OpenCV's header is not const-correct; nothing writes it).
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr = buffer(cv::Rect(0, 0, w, h));
  cv::Mat into = bgr(inside);
  cv::cvtColor(rgb(inside), into, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace socnav::perception::vision
