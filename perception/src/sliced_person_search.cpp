#include "socnav/perception/sliced_person_search.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/perception/depth_median.hpp"

namespace socnav::perception {

PixelRect SlicedPersonSearch::slice(std::uint32_t k, int width, int height, float fx_px) const {
  const std::uint32_t n = std::max<std::uint32_t>(1, config_.slices);
  const int overlap = static_cast<int>(std::lround(fx_px * config_.overlap_m_at_3m / 3.0f));
  const int step = (width + static_cast<int>(n) - 1) / static_cast<int>(n);
  const int x0 = std::max(0, static_cast<int>(k % n) * step - overlap / 2);
  const int x1 = std::min(width, static_cast<int>(k % n + 1) * step + overlap / 2);
  return {x0, 0, x1 - x0, height};
}

bool SlicedPersonSearch::search(const hal::RgbdFrame& frame, ImagePersonFinder& finder,
                                Probes& out) {
  out.clear();
  const hal::CameraIntrinsics& k = frame.intrinsics;
  if (k.width_px == 0 || k.height_px == 0 || !(k.fx_px > 0.0f)) return true;
  const PixelRect region = slice(next_slice_, k.width_px, k.height_px, k.fx_px);
  next_slice_ = (next_slice_ + 1) % std::max<std::uint32_t>(1, config_.slices);
  ++slices_searched_;
  if (!finder.find(frame, region, found_)) {
    ++failures_;
    return false;
  }
  const auto near_mm = static_cast<std::int32_t>(std::lround(config_.min_depth_m * 1000.0f));
  const auto far_mm = static_cast<std::int32_t>(std::lround(config_.max_depth_m * 1000.0f));
  for (const PixelRect& box : found_) {
    ++people_found_;
    const std::uint16_t depth_mm =
        median_depth_mm(frame, central_third(box), near_mm, far_mm, depth_samples_);
    if (depth_mm == 0) {
      ++without_depth_;
      continue;
    }
    const float depth_m = 1e-3f * depth_mm;
    const float centre_u = static_cast<float>(box.x) + 0.5f * static_cast<float>(box.width);
    const float lateral = (k.cx_px - centre_u) * depth_m / k.fx_px;
    const PersonProbe probe{std::atan2(lateral, depth_m),
                            std::hypot(lateral, depth_m) + config_.centre_behind_m};
    if (!out.try_push_back(probe)) break;  // as many as the finder's list holds
  }
  return true;
}

}  // namespace socnav::perception
