#pragma once
// The exact Euclidean distance transform of a grid (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012): for every cell, the squared distance in cells to the
// nearest seed cell. The obstacle map's inflation and the clearance of its pixels both use it.
// Initialisation only: it uses heap scratch space.
#include <cstddef>
#include <vector>

namespace socnav::planner {

// "No seed in this line": large enough to lose against any real distance, finite so that the
// envelope arithmetic stays defined.
inline constexpr double kNoSeed = 1e18;

// `grid` holds width * height values, row by row: 0 at the seeds, kNoSeed elsewhere. On return
// each holds its squared distance, in cells, to the nearest seed (kNoSeed or more when there is
// none).
void squared_distance_transform(std::size_t width, std::size_t height, std::vector<double>& grid);

}  // namespace socnav::planner
