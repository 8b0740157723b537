#pragma once
// A camera frame's colour as the OpenCV detectors want it: BGR, in a buffer the caller keeps
// (made once, the frame's largest size), with only the region a detector will read converted.
#include <opencv2/core.hpp>

#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::perception::vision {

// A BGR buffer for the largest frame: make it before the loop.
cv::Mat make_frame_buffer();
// The frame-sized part of `buffer`, with `region` (clipped to the frame) converted from the
// frame's RGB. Empty when the frame does not fit the buffer or the region misses it. Throws
// cv::Exception as OpenCV does: call it where that is caught.
cv::Mat bgr_region(const hal::RgbdFrame& frame, const cv::Rect& region, cv::Mat& buffer);

}  // namespace socnav::perception::vision
