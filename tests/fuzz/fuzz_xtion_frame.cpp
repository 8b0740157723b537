// libFuzzer target: an OpenNI2 frame as a device could describe it (its size, stride, pixel
// format and data size; the first 10 bytes pick them, the rest is the data) through the Xtion
// driver's copy into the 640 x 480 buffers. Invariants: a frame is copied only when it is the
// stream's size and its rows fit the data; each copied row is the frame's row at its stride.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "socnav/drivers/xtion/frame_copy.hpp"

namespace xtion = socnav::drivers::xtion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 10) return 0;
  // The stream: small sizes, so that the fuzzer reaches whole frames.
  const int stream_w = 1 + data[0] % 16, stream_h = 1 + data[1] % 16;
  xtion::FrameView f;
  f.width = static_cast<std::int8_t>(data[2]);
  f.height = static_cast<std::int8_t>(data[3]);
  std::int32_t stride = 0;
  std::memcpy(&stride, data + 4, 4);
  f.stride_bytes = stride % 4096;
  f.layout = static_cast<xtion::PixelLayout>(data[8] % 4);
  const bool colour = data[9] % 2 == 1;
  f.data = data + 10;
  f.data_bytes = size - 10;
  static std::array<std::uint16_t, 640 * 480> depth;
  static std::array<std::uint8_t, 640 * 480 * 3> rgb;
  const xtion::FrameCopy result = colour ? xtion::copy_colour(f, stream_w, stream_h, rgb)
                                         : xtion::copy_depth(f, stream_w, stream_h, depth);
  if (result != xtion::FrameCopy::kCopied) return 0;
  if (f.width != stream_w || f.height != stream_h) std::abort();
  const std::size_t pixel = colour ? 3 : 2;
  const std::size_t row = static_cast<std::size_t>(stream_w) * pixel;
  const auto rows = static_cast<std::size_t>(stream_h);
  if ((rows - 1) * static_cast<std::size_t>(f.stride_bytes) + row > f.data_bytes) std::abort();
  const bool scaled = !colour && f.layout == xtion::PixelLayout::kDepth100um;
  if (!scaled) {
    const auto* out = colour ? rgb.data() : reinterpret_cast<const std::uint8_t*>(depth.data());
    for (std::size_t r = 0; r < rows; ++r) {
      if (std::memcmp(out + r * row, data + 10 + r * static_cast<std::size_t>(f.stride_bytes),
                      row) != 0) {
        std::abort();
      }
    }
  }
  return 0;
}
