#include "socnav/planner/free_space_regions.hpp"

#include <cmath>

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
  // A speck the planner passes is not inflated, and counts as free space.
  label_regions(
      [&](std::uint32_t i, std::uint32_t j) {
        return map.state(i, j) == PixelState::kFree || !map.blocked(i, j);
      },
      free_);
  label_regions([&](std::uint32_t i, std::uint32_t j) { return !map.blocked(i, j); }, robot_);
}

template <typename Passable>
void FreeSpaceRegions::label_regions(Passable passable, std::vector<std::uint32_t>& label) {
  const std::size_t pixels = std::size_t{width_} * height_;
  label.assign(pixels, kNone);
  queue_.resize(pixels);
  std::uint32_t regions = 0;
  for (std::size_t seed = 0; seed < pixels; ++seed) {
    if (label[seed] != kNone) continue;
    if (!passable(static_cast<std::uint32_t>(seed % width_),
                  static_cast<std::uint32_t>(seed / width_))) {
      continue;
    }
    const std::uint32_t id = ++regions;
    // Each pixel enters the queue once (labelled as it enters): the queue holds the map.
    std::size_t head = 0, tail = 0;
    label[seed] = id;
    queue_[tail++] = static_cast<std::uint32_t>(seed);
    while (head < tail) {
      const std::uint32_t k = queue_[head++];
      const auto i = static_cast<std::int64_t>(k % width_),
                 j = static_cast<std::int64_t>(k / width_);
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        for (std::int64_t di = -1; di <= 1; ++di) {
          const std::int64_t ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= width_ || nj >= height_) continue;
          const auto nk = static_cast<std::size_t>(nj * width_ + ni);
          if (label[nk] != kNone) continue;
          if (!passable(static_cast<std::uint32_t>(ni), static_cast<std::uint32_t>(nj))) continue;
          label[nk] = id;
          queue_[tail++] = static_cast<std::uint32_t>(nk);
        }
      }
    }
  }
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
