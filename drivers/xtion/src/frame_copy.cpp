#include "socnav/drivers/xtion/frame_copy.hpp"

#include <cstring>

namespace socnav::drivers::xtion {

const char* to_string(FrameCopy result) {
  switch (result) {
    case FrameCopy::kCopied:
      return "copied";
    case FrameCopy::kWrongSize:
      return "another size than the stream's";
    case FrameCopy::kWrongLayout:
      return "another pixel format than the stream's";
    case FrameCopy::kBadStride:
      return "a row stride shorter than a row or not whole pixels";
    case FrameCopy::kShort:
      return "fewer bytes than its rows need";
  }
  return "?";
}

namespace {

// Checks the frame against the stream's size, a row of `pixel_bytes` pixels, the output's room;
// then copies each row, `row_bytes` of it, from its stride.
FrameCopy copy_rows(const FrameView& f, int width, int height, std::size_t pixel_bytes,
                    std::uint8_t* out, std::size_t out_bytes) {
  if (f.width != width || f.height != height || width <= 0 || height <= 0) {
    return FrameCopy::kWrongSize;
  }
  const std::size_t row_bytes = static_cast<std::size_t>(width) * pixel_bytes;
  if (f.stride_bytes <= 0 || static_cast<std::size_t>(f.stride_bytes) < row_bytes ||
      static_cast<std::size_t>(f.stride_bytes) % pixel_bytes != 0) {
    return FrameCopy::kBadStride;
  }
  const auto stride = static_cast<std::size_t>(f.stride_bytes);
  const auto rows = static_cast<std::size_t>(height);
  // The last row needs only its pixels, not its padding.
  if (f.data == nullptr || f.data_bytes < (rows - 1) * stride + row_bytes) return FrameCopy::kShort;
  if (out_bytes < rows * row_bytes) return FrameCopy::kWrongSize;
  const auto* in = static_cast<const std::uint8_t*>(f.data);
  for (std::size_t r = 0; r < rows; ++r)
    std::memcpy(out + r * row_bytes, in + r * stride, row_bytes);
  return FrameCopy::kCopied;
}

}  // namespace

FrameCopy copy_depth(const FrameView& f, int width, int height, std::span<std::uint16_t> out_mm) {
  if (f.layout != PixelLayout::kDepth1mm && f.layout != PixelLayout::kDepth100um) {
    return FrameCopy::kWrongLayout;
  }
  const FrameCopy copied = copy_rows(
      f, width, height, 2, reinterpret_cast<std::uint8_t*>(out_mm.data()), out_mm.size() * 2);
  if (copied == FrameCopy::kCopied && f.layout == PixelLayout::kDepth100um) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    for (std::size_t i = 0; i < pixels; ++i) out_mm[i] = static_cast<std::uint16_t>(out_mm[i] / 10);
  }
  return copied;
}

FrameCopy copy_colour(const FrameView& f, int width, int height, std::span<std::uint8_t> out_rgb) {
  if (f.layout != PixelLayout::kRgb888) return FrameCopy::kWrongLayout;
  return copy_rows(f, width, height, 3, out_rgb.data(), out_rgb.size());
}

}  // namespace socnav::drivers::xtion
