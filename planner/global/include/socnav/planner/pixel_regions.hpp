#pragma once
// The 8-connected regions of an image's pixels: each pixel that `passable(k)` accepts (k = j *
// width + i) gets its region's label (1, 2, ...), every other pixel 0. A breadth-first walk from
// each unlabelled passable pixel; each pixel enters the queue once, as it is labelled. The map's
// free space and the robot's room (FreeSpaceRegions) and map_routes' clear routes are labelled by
// it. Initialisation and tools only: `labels` and `queue` are resized to the image on the heap.
#include <cstdint>
#include <vector>

namespace socnav::planner {

// Returns the number of regions.
template <typename Passable>
std::uint32_t label_pixel_regions(std::uint32_t width, std::uint32_t height, Passable passable,
                                  std::vector<std::uint32_t>& labels,
                                  std::vector<std::uint32_t>& queue) {
  const std::size_t pixels = std::size_t{width} * height;
  labels.assign(pixels, 0);
  queue.resize(pixels);
  std::uint32_t regions = 0;
  for (std::size_t seed = 0; seed < pixels; ++seed) {
    if (labels[seed] != 0 || !passable(seed)) continue;
    const std::uint32_t id = ++regions;
    std::size_t head = 0, tail = 0;
    labels[seed] = id;
    queue[tail++] = static_cast<std::uint32_t>(seed);
    while (head < tail) {
      const std::uint32_t k = queue[head++];
      const std::int64_t i = k % width, j = k / width;
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        for (std::int64_t di = -1; di <= 1; ++di) {
          const std::int64_t ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= width || nj >= height) continue;
          const auto nk = static_cast<std::size_t>(nj * width + ni);
          if (labels[nk] != 0 || !passable(nk)) continue;
          labels[nk] = id;
          queue[tail++] = static_cast<std::uint32_t>(nk);
        }
      }
    }
  }
  return regions;
}

}  // namespace socnav::planner
