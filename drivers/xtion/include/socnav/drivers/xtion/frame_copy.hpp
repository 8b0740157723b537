#pragma once
// An OpenNI2 video frame's pixels into the camera's fixed buffers, row by row by the frame's own
// stride: a device may pad its rows, and its data size and stride are the device's word, checked
// before a byte is read. Plain C++ (no OpenNI2), so that it is tested and fuzzed on every target.
#include <cstddef>
#include <cstdint>
#include <span>

namespace socnav::drivers::xtion {

enum class PixelLayout : std::uint8_t { kDepth1mm, kDepth100um, kRgb888, kOther };

// What openni::VideoFrameRef says of a frame.
struct FrameView {
  int width = 0;
  int height = 0;
  int stride_bytes = 0;
  PixelLayout layout = PixelLayout::kOther;
  const void* data = nullptr;
  std::size_t data_bytes = 0;
};

enum class FrameCopy : std::uint8_t {
  kCopied,
  kWrongSize,    // not the size the stream was opened at
  kWrongLayout,  // not a layout this stream carries
  kBadStride,    // shorter than a row, or not a whole number of pixels
  kShort,        // fewer bytes than its rows need
};
const char* to_string(FrameCopy result);

// A depth frame of exactly `width` x `height` into `out_mm` (millimetres; 100 um units divided
// down), which holds at least width * height values.
FrameCopy copy_depth(const FrameView& frame, int width, int height,
                     std::span<std::uint16_t> out_mm);
// A colour frame (RGB888) of exactly `width` x `height` into `out_rgb` (3 bytes a pixel).
FrameCopy copy_colour(const FrameView& frame, int width, int height,
                      std::span<std::uint8_t> out_rgb);

}  // namespace socnav::drivers::xtion
