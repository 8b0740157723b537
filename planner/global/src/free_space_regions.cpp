#include "socnav/planner/free_space_regions.hpp"

#include <cmath>

#include "socnav/planner/pixel_regions.hpp"

namespace socnav::planner {
namespace {

// How far from a point label_near looks for a labelled pixel.
constexpr int kNearPixels = 3;

}  // namespace

const char* to_string(Separation separation) {
  switch (separation) {
    case Separation::kJoined:
      return "the robot fits the whole way, but the planning grid's cells do not: finer cells "
             "(planner.global_resolution_m) would find it";
    case Separation::kDisconnected:
      return "no free space joins them";
    case Separation::kNarrow:
      return "free space joins them, but through a passage narrower than the robot";
  }
  return "?";
}

void FreeSpaceRegions::label(const ObstacleMap& map) {
  width_ = map.width();
  height_ = map.height();
  resolution_m_ = map.resolution_m();
  origin_x_m_ = map.origin_x_m();
  origin_y_m_ = map.origin_y_m();
  const auto i = [&](std::size_t k) { return static_cast<std::uint32_t>(k % width_); };
  const auto j = [&](std::size_t k) { return static_cast<std::uint32_t>(k / width_); };
  // A speck the planner passes is not inflated, and counts as free space.
  (void)label_pixel_regions(
      width_, height_,
      [&](std::size_t k) {
        return map.state(i(k), j(k)) == PixelState::kFree || !map.blocked(i(k), j(k));
      },
      free_, queue_);
  (void)label_pixel_regions(
      width_, height_, [&](std::size_t k) { return !map.blocked(i(k), j(k)); }, robot_, queue_);
}

std::uint32_t FreeSpaceRegions::label_near(const std::vector<std::uint32_t>& label, double x_m,
                                           double y_m) const {
  const auto ci = static_cast<std::int64_t>(std::floor((x_m - origin_x_m_) / resolution_m_));
  const auto cj = static_cast<std::int64_t>(std::floor((y_m - origin_y_m_) / resolution_m_));
  std::uint32_t best = kNone;
  std::int64_t best_d2 = 0;
  for (std::int64_t dj = -kNearPixels; dj <= kNearPixels; ++dj) {
    for (std::int64_t di = -kNearPixels; di <= kNearPixels; ++di) {
      const std::int64_t i = ci + di, j = cj + dj;
      if (i < 0 || j < 0 || i >= width_ || j >= height_) continue;
      const std::uint32_t here = label[static_cast<std::size_t>(j * width_ + i)];
      const std::int64_t d2 = di * di + dj * dj;
      if (here != kNone && (best == kNone || d2 < best_d2)) {
        best = here;
        best_d2 = d2;
      }
    }
  }
  return best;
}

Separation FreeSpaceRegions::separation(double x0_m, double y0_m, double x1_m, double y1_m) const {
  const std::uint32_t free0 = label_near(free_, x0_m, y0_m);
  const std::uint32_t free1 = label_near(free_, x1_m, y1_m);
  if (free0 == kNone || free0 != free1) return Separation::kDisconnected;
  const std::uint32_t robot0 = label_near(robot_, x0_m, y0_m);
  const std::uint32_t robot1 = label_near(robot_, x1_m, y1_m);
  if (robot0 == kNone || robot0 != robot1) return Separation::kNarrow;
  return Separation::kJoined;
}

}  // namespace socnav::planner
