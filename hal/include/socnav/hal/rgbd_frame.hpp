#pragma once
// A registered colour + depth frame with fixed capacity (an Xtion streams 640 x 480). The caller
// owns the storage (it is large: keep it static), the camera fills it.
#include <array>
#include <cstdint>

#include "socnav/hal/time.hpp"

namespace socnav::hal {

// Pinhole intrinsics of the depth-registered colour image, in pixels.
struct CameraIntrinsics {
  float fx_px = 0.0f;
  float fy_px = 0.0f;
  float cx_px = 0.0f;
  float cy_px = 0.0f;
  std::uint16_t width_px = 0;
  std::uint16_t height_px = 0;
};

struct RgbdFrame {
  static constexpr std::uint16_t kMaxWidthPx = 640;
  static constexpr std::uint16_t kMaxHeightPx = 480;
  static constexpr std::uint32_t kMaxPixels = std::uint32_t{kMaxWidthPx} * kMaxHeightPx;
  static constexpr std::uint16_t kNoDepth = 0;  // OpenNI's value for "no measurement"

  TimeNs stamp_ns = 0;
  std::uint32_t sequence = 0;
  CameraIntrinsics intrinsics;
  std::array<std::uint8_t, kMaxPixels * 3> rgb{};    // row-major, R G B, width_px per row
  std::array<std::uint16_t, kMaxPixels> depth_mm{};  // registered to the colour image

  std::uint32_t pixel_index(std::uint16_t u, std::uint16_t v) const {
    return std::uint32_t{v} * intrinsics.width_px + u;
  }
};

}  // namespace socnav::hal
