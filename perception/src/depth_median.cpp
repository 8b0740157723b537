#include "socnav/perception/depth_median.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::perception {

std::uint16_t median_depth_mm(const hal::RgbdFrame& frame, const PixelRect& r, std::int32_t near_mm,
                              std::int32_t far_mm, std::span<std::uint16_t> samples) {
  const int w = frame.intrinsics.width_px, h = frame.intrinsics.height_px;
  const int x0 = std::max(0, r.x), y0 = std::max(0, r.y);
  const int x1 = std::min(w - 1, r.x + r.width - 1), y1 = std::min(h - 1, r.y + r.height - 1);
  if (x1 < x0 || y1 < y0 || samples.empty()) return 0;
  const float area = static_cast<float>(x1 - x0 + 1) * static_cast<float>(y1 - y0 + 1);
  const int stride = std::max(
      1, static_cast<int>(std::ceil(std::sqrt(area / static_cast<float>(samples.size())))));
  std::size_t n = 0;
  for (int v = y0; v <= y1; v += stride) {
    for (int u = x0; u <= x1 && n < samples.size(); u += stride) {
      const std::int32_t d = frame.depth_mm[static_cast<std::size_t>(v * w + u)];
      if (d != hal::RgbdFrame::kNoDepth && d >= near_mm && d <= far_mm) {
        samples[n++] = static_cast<std::uint16_t>(d);
      }
    }
  }
  if (n == 0) return 0;
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(n / 2),
                   samples.begin() + static_cast<std::ptrdiff_t>(n));
  return samples[n / 2];
}

PixelRect central_third(const PixelRect& r) {
  return {r.x + r.width / 3, r.y + r.height / 3, r.width - 2 * (r.width / 3),
          r.height - 2 * (r.height / 3)};
}

}  // namespace socnav::perception
