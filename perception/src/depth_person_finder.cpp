#include "socnav/perception/depth_person_finder.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/perception/depth_median.hpp"

namespace socnav::perception {

void DepthPersonFinder::find(const hal::RgbdFrame& frame, float camera_height_m,
                             std::span<const PersonProbe> probes, Boxes& out) {
  out.clear();
  for (std::size_t i = 0; i < probes.size(); ++i) {
    PersonBox box;
    if (!find_one(frame, camera_height_m, probes[i], box)) {
      ++unconfirmed_;
      continue;
    }
    box.probe = static_cast<std::uint16_t>(i);
    if (!out.try_push_back(box)) ++overflows_;
  }
}

bool DepthPersonFinder::find_one(const hal::RgbdFrame& frame, float camera_height_m,
                                 const PersonProbe& probe, PersonBox& box) {
  const hal::CameraIntrinsics& k = frame.intrinsics;
  const int w = k.width_px, h = k.height_px;
  if (w <= 0 || h <= 0 || !(k.fx_px > 0.0f) || !(k.fy_px > 0.0f)) return false;
  if (!std::isfinite(probe.bearing_rad) || !std::isfinite(probe.range_m)) return false;
  // The forward depth of the probe and the columns of its band.
  const float z = probe.range_m * std::cos(probe.bearing_rad);
  if (z < 0.3f) return false;
  const float u0 = k.cx_px - k.fx_px * std::tan(probe.bearing_rad);
  const float half_px = k.fx_px * config_.half_width_m / z;
  const int c0 = std::max(0, static_cast<int>(std::floor(u0 - half_px)));
  const int c1 = std::min(w - 1, static_cast<int>(std::ceil(u0 + half_px)));
  if (c1 < c0) return false;
  const auto near_mm =
      static_cast<std::int32_t>(std::lround((z - config_.depth_nearer_m) * 1000.0f));
  const auto far_mm =
      static_cast<std::int32_t>(std::lround((z + config_.depth_further_m) * 1000.0f));

  int top = h, bottom = -1, left = w, right = -1;
  for (int u = c0; u <= c1; ++u) {
    std::int16_t t = -1, b = -1;
    for (int v = 0; v < h; ++v) {
      const std::int32_t d = frame.depth_mm[static_cast<std::size_t>(v * w + u)];
      if (d == hal::RgbdFrame::kNoDepth || d < near_mm || d > far_mm) continue;
      if (t < 0) t = static_cast<std::int16_t>(v);
      b = static_cast<std::int16_t>(v);
    }
    top_[static_cast<std::size_t>(u)] = t;
    bottom_[static_cast<std::size_t>(u)] = b;
    if (t < 0) continue;
    // A column counts when it stands tall enough at this depth: not a floor patch.
    if ((b - t + 1) < k.fy_px * 0.5f * config_.min_height_m / z) continue;
    top = std::min(top, static_cast<int>(t));
    bottom = std::max(bottom, static_cast<int>(b));
    left = std::min(left, u);
    right = std::max(right, u);
  }
  if (right < left) return false;
  // The silhouette must stand where the laser points, not be the edge of a neighbour in the band.
  if (std::abs(0.5f * static_cast<float>(left + right) - u0) > 0.5f * half_px) return false;
  // Tall enough overall: from the crown to the lowest row seen (the image may cut the legs).
  const float top_height = camera_height_m + (k.cy_px - static_cast<float>(top)) * z / k.fy_px;
  const float bottom_height =
      camera_height_m + (k.cy_px - static_cast<float>(bottom)) * z / k.fy_px;
  const bool cut_below = bottom >= h - 1;
  if (top_height - (cut_below ? 0.0f : bottom_height) < config_.min_height_m) return false;

  box.body = {left, top, right - left + 1, bottom - top + 1};
  // The median depth over the central third of the box.
  const std::uint16_t median_mm =
      median_depth_mm(frame, central_third(box.body), near_mm, far_mm, depth_samples_);
  if (median_mm == 0) return false;
  const float depth_m = 1e-3f * median_mm;
  const float centre_u = 0.5f * static_cast<float>(left + right);
  const float lateral = (k.cx_px - centre_u) * depth_m / k.fx_px;
  box.bearing_rad = std::atan2(lateral, depth_m);
  box.range_m = std::hypot(lateral, depth_m) + config_.centre_behind_m;

  // The head: the silhouette's crown, a head's height down; its columns, those whose top is
  // within that band, centred on them.
  const int head_rows =
      std::max(2, static_cast<int>(std::lround(k.fy_px * config_.head_height_m / depth_m)));
  int hl = w, hr = -1;
  for (int u = left; u <= right; ++u) {
    const std::int16_t t = top_[static_cast<std::size_t>(u)];
    if (t >= 0 && t < top + head_rows / 2) {
      hl = std::min(hl, u);
      hr = std::max(hr, u);
    }
  }
  if (hr < hl) return false;
  const int max_cols =
      static_cast<int>(std::lround(1.5f * k.fx_px * config_.head_width_m / depth_m));
  if (hr - hl + 1 > max_cols) {  // the band's top is not a head (a wall edge at the same depth)
    return false;
  }
  // A crown on the image's top row may be cut: the head is then out of view, no face to see.
  box.head = top > 0 ? PixelRect{hl, top, hr - hl + 1, std::min(head_rows, h - top)} : PixelRect{};
  return true;
}

}  // namespace socnav::perception
