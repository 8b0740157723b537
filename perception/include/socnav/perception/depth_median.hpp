#pragma once
// The median depth over a rectangle of a registered depth image, counting only the pixels within a
// depth window (the body being measured, not the wall behind it or a hand in front). Rows and
// columns are subsampled evenly so that at most `samples.size()` pixels are read: fixed buffers,
// bounded work, whatever the rectangle's size.
#include <cstdint>
#include <span>

#include "socnav/hal/rgbd_frame.hpp"
#include "socnav/perception/grey_image.hpp"

namespace socnav::perception {

// 0 when no pixel of `r` (clipped to the frame) has a depth in [near_mm, far_mm].
std::uint16_t median_depth_mm(const hal::RgbdFrame& frame, const PixelRect& r, std::int32_t near_mm,
                              std::int32_t far_mm, std::span<std::uint16_t> samples);

// The central third of `r` in both directions: where a person's box is their body.
PixelRect central_third(const PixelRect& r);

}  // namespace socnav::perception
