#include "socnav/drivers/xtion/frame_copy.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace socnav::drivers::xtion {
namespace {

// A depth frame of w x h whose rows are `pad` bytes longer than their pixels, each pixel holding
// its own index (so that a row copied from the wrong place shows).
std::vector<std::uint8_t> padded_depth(int w, int h, int pad) {
  const int stride = w * 2 + pad;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(stride) * h, 0xEE);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const auto v = static_cast<std::uint16_t>(r * w + c);
      std::memcpy(&bytes[static_cast<std::size_t>(r) * stride + c * 2], &v, 2);
    }
  }
  return bytes;
}

TEST(FrameCopy, RowsPaddedByTheDeviceAreCopiedByTheirStride) {
  constexpr int w = 5, h = 4;
  for (const int pad : {0, 2, 6, 64}) {
    const std::vector<std::uint8_t> bytes = padded_depth(w, h, pad);
    FrameView f{w, h, w * 2 + pad, PixelLayout::kDepth1mm, bytes.data(), bytes.size()};
    std::vector<std::uint16_t> out(w * h, 0);
    ASSERT_EQ(copy_depth(f, w, h, out), FrameCopy::kCopied) << pad;
    for (int i = 0; i < w * h; ++i) EXPECT_EQ(out[i], i) << "pad " << pad;
    // The last row needs its pixels only, not its padding.
    f.data_bytes = bytes.size() - static_cast<std::size_t>(pad);
    EXPECT_EQ(copy_depth(f, w, h, out), FrameCopy::kCopied);
    f.data_bytes -= 1;
    EXPECT_EQ(copy_depth(f, w, h, out), FrameCopy::kShort);
  }
}

TEST(FrameCopy, HundredMicronDepthIsMillimetresAndColourIsThreeBytesAPixel) {
  const std::uint16_t um100[4] = {10, 25, 0, 65535};
  FrameView d{2, 2, 4, PixelLayout::kDepth100um, um100, sizeof um100};
  std::vector<std::uint16_t> mm(4);
  ASSERT_EQ(copy_depth(d, 2, 2, mm), FrameCopy::kCopied);
  EXPECT_EQ(mm, (std::vector<std::uint16_t>{1, 2, 0, 6553}));
  const std::uint8_t rgb[2 * 9] = {1, 2, 3, 4, 5, 6, 0, 0, 0, 7, 8, 9, 10, 11, 12, 0, 0, 0};
  FrameView c{2, 2, 9, PixelLayout::kRgb888, rgb, sizeof rgb};  // 3 bytes of padding a row
  std::vector<std::uint8_t> out(12);
  ASSERT_EQ(copy_colour(c, 2, 2, out), FrameCopy::kCopied);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
}

TEST(FrameCopy, OddSizesStridesAndLayoutsAreRefusedUnread) {
  const std::vector<std::uint8_t> bytes = padded_depth(4, 3, 0);
  std::vector<std::uint16_t> out(12);
  const auto depth = [&](int w, int h, int stride, PixelLayout layout, std::size_t n) {
    return copy_depth({w, h, stride, layout, bytes.data(), n}, 4, 3, out);
  };
  EXPECT_EQ(depth(4, 3, 8, PixelLayout::kDepth1mm, bytes.size()), FrameCopy::kCopied);
  EXPECT_EQ(depth(5, 3, 10, PixelLayout::kDepth1mm, bytes.size()), FrameCopy::kWrongSize);
  EXPECT_EQ(depth(4, 2, 8, PixelLayout::kDepth1mm, bytes.size()), FrameCopy::kWrongSize);
  EXPECT_EQ(depth(4, 3, 7, PixelLayout::kDepth1mm, bytes.size()), FrameCopy::kBadStride);
  EXPECT_EQ(depth(4, 3, 9, PixelLayout::kDepth1mm, 100), FrameCopy::kBadStride);  // half a pixel
  EXPECT_EQ(depth(4, 3, -8, PixelLayout::kDepth1mm, bytes.size()), FrameCopy::kBadStride);
  EXPECT_EQ(depth(4, 3, 8, PixelLayout::kRgb888, bytes.size()), FrameCopy::kWrongLayout);
  EXPECT_EQ(depth(4, 3, 8, PixelLayout::kOther, bytes.size()), FrameCopy::kWrongLayout);
  EXPECT_EQ(depth(4, 3, 8, PixelLayout::kDepth1mm, 23), FrameCopy::kShort);
  EXPECT_EQ(copy_depth({0, 0, 0, PixelLayout::kDepth1mm, nullptr, 0}, 0, 0, out),
            FrameCopy::kWrongSize);
  // An output too small for the stream's size is refused, not overrun.
  std::vector<std::uint16_t> small(11);
  EXPECT_EQ(copy_depth({4, 3, 8, PixelLayout::kDepth1mm, bytes.data(), bytes.size()}, 4, 3, small),
            FrameCopy::kWrongSize);
}

}  // namespace
}  // namespace socnav::drivers::xtion
