#include "socnav/planner/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "socnav/planner/distance_field.hpp"

namespace socnav::planner {
namespace {

// The distance in pixels from pixel (i, j) of a w x h map to the centre of the nearest pixel
// past its edge: the outside is an obstacle to the inflation and the clearances alike.
double pixels_to_outside(std::size_t i, std::size_t j, std::size_t w, std::size_t h) {
  return static_cast<double>(std::min(std::min(i + 1, w - i), std::min(j + 1, h - j)));
}

}  // namespace

hal::Status ObstacleMap::assign(std::uint32_t width, std::uint32_t height, double resolution_m,
                                double origin_x_m, double origin_y_m,
                                std::span<const std::uint8_t> states) {
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    return hal::Error::make(hal::ErrorCode::kCapacity,
                            "map of %ux%u pixels: must be non-empty and at most %ux%u", width,
                            height, kMaxSide, kMaxSide);
  }
  if (states.size() != std::size_t{width} * height || !(resolution_m > 0.0) ||
      !std::isfinite(origin_x_m) || !std::isfinite(origin_y_m)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "map: %zu pixels for %ux%u, resolution %g m", states.size(), width,
                            height, resolution_m);
  }
  width_ = width;
  height_ = height;
  resolution_m_ = resolution_m;
  origin_x_m_ = origin_x_m;
  origin_y_m_ = origin_y_m;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const std::uint8_t s = states[k];
    pixels_[k] = s <= 2 ? s : static_cast<std::uint8_t>(PixelState::kUnknown);
    if (s != 0) pixels_[k] |= kInflatedBit;  // an obstacle is blocked before any inflation
  }
  inflation_radius_m_ = 0.0;
  return hal::Status::success();
}

std::vector<bool> ObstacleMap::find_specks(std::uint32_t max_pixels) {
  const std::size_t w = width_, h = height_;
  std::vector<bool> speck(w * h, false);
  speck_pixels_ = specks_ = 0;
  if (max_pixels == 0) return speck;
  std::vector<bool> seen(w * h, false);
  std::vector<std::size_t> group, stack;
  for (std::size_t seed = 0; seed < w * h; ++seed) {
    if ((pixels_[seed] & kStateMask) == 0 || seen[seed]) continue;
    // The whole group, walked with an explicit stack; judged once it is known to be small.
    group.clear();
    stack.assign(1, seed);
    seen[seed] = true;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      group.push_back(k);
      const std::size_t i = k % w, j = k / w;
      for (std::size_t nj = j > 0 ? j - 1 : 0; nj <= std::min(j + 1, h - 1); ++nj) {
        for (std::size_t ni = i > 0 ? i - 1 : 0; ni <= std::min(i + 1, w - 1); ++ni) {
          const std::size_t n = nj * w + ni;
          if ((pixels_[n] & kStateMask) != 0 && !seen[n]) {
            seen[n] = true;
            stack.push_back(n);
          }
        }
      }
    }
    // A group touching the map's edge joins the outside, which is an obstacle: never a speck.
    const bool on_edge = std::any_of(group.begin(), group.end(), [&](std::size_t k) {
      return k % w == 0 || k % w == w - 1 || k / w == 0 || k / w == h - 1;
    });
    if (group.size() > max_pixels || on_edge) continue;
    for (std::size_t k : group) speck[k] = true;
    speck_pixels_ += static_cast<std::uint32_t>(group.size());
    ++specks_;
  }
  return speck;
}

void ObstacleMap::inflate(double radius_m, std::uint32_t speck_max_pixels) {
  inflation_radius_m_ = radius_m;
  const std::size_t w = width_, h = height_;
  const std::vector<bool> speck = find_specks(speck_max_pixels);
  std::vector<double> grid(w * h);
  for (std::size_t k = 0; k < w * h; ++k)
    grid[k] = (pixels_[k] & kStateMask) != 0 && !speck[k] ? 0.0 : kNoSeed;
  squared_distance_transform(w, h, grid);
  const double reach_px = radius_m / resolution_m_ + std::numbers::sqrt2 / 2.0;
  const double reach2 = reach_px * reach_px;
  // The outside is an obstacle too (blocked_at says so): the robot keeps its body on the map.
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t i = 0; i < w; ++i) {
      const std::size_t k = j * w + i;
      const double edge = pixels_to_outside(i, j, w, h);
      const bool blocked = grid[k] <= reach2 || edge * edge <= reach2;
      pixels_[k] =
          static_cast<std::uint8_t>((pixels_[k] & kStateMask) | (blocked ? kInflatedBit : 0));
    }
  }
}

void ObstacleMap::distances_m(std::uint8_t seed_bits, std::vector<float>& out) const {
  const std::size_t w = width_, h = height_;
  std::vector<double> grid(w * h);
  for (std::size_t k = 0; k < w * h; ++k) grid[k] = (pixels_[k] & seed_bits) != 0 ? 0.0 : kNoSeed;
  squared_distance_transform(w, h, grid);
  out.resize(w * h);
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t i = 0; i < w; ++i) {
      const double d = std::min(std::sqrt(grid[j * w + i]), pixels_to_outside(i, j, w, h));
      out[j * w + i] = static_cast<float>(d * resolution_m_);
    }
  }
}

bool ObstacleMap::blocked_at(double x_m, double y_m) const {
  const double gx = std::floor((x_m - origin_x_m_) / resolution_m_);
  const double gy = std::floor((y_m - origin_y_m_) / resolution_m_);
  if (gx < 0 || gy < 0 || gx >= width_ || gy >= height_) return true;
  return (pixels_[index(static_cast<std::uint32_t>(gx), static_cast<std::uint32_t>(gy))] &
          kInflatedBit) != 0;
}

bool ObstacleMap::obstacle_near(double x_m, double y_m, double tolerance_m) const {
  const auto pixel = [&](double v, double origin) {
    return static_cast<long>(std::floor((v - origin) / resolution_m_));
  };
  const long i0 = pixel(x_m - tolerance_m, origin_x_m_), i1 = pixel(x_m + tolerance_m, origin_x_m_);
  const long j0 = pixel(y_m - tolerance_m, origin_y_m_), j1 = pixel(y_m + tolerance_m, origin_y_m_);
  if (i0 < 0 || j0 < 0 || i1 >= static_cast<long>(width_) || j1 >= static_cast<long>(height_))
    return true;
  for (long j = j0; j <= j1; ++j) {
    for (long i = i0; i <= i1; ++i) {
      if (state(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)) != PixelState::kFree)
        return true;
    }
  }
  return false;
}

bool ObstacleMap::segment_keeps_clear(double x0_m, double y0_m, double x1_m, double y1_m,
                                      double clearance_m) const {
  constexpr double kStepM = 0.05;
  const double length = std::hypot(x1_m - x0_m, y1_m - y0_m);
  const auto steps = static_cast<std::uint64_t>(std::ceil(length / kStepM));
  for (std::uint64_t s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / static_cast<double>(steps);
    if (obstacle_near(x0_m + t * (x1_m - x0_m), y0_m + t * (y1_m - y0_m), clearance_m))
      return false;
  }
  return true;
}

bool ObstacleMap::segment_clear(double x0_m, double y0_m, double x1_m, double y1_m) const {
  const double length = std::hypot(x1_m - x0_m, y1_m - y0_m);
  const auto steps = static_cast<std::uint64_t>(std::ceil(length / (0.25 * resolution_m_)));
  for (std::uint64_t s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / static_cast<double>(steps);
    if (blocked_at(x0_m + t * (x1_m - x0_m), y0_m + t * (y1_m - y0_m))) return false;
  }
  return true;
}

}  // namespace socnav::planner
