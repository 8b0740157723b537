#include "socnav/planner/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "socnav/planner/distance_field.hpp"

namespace socnav::planner {

hal::Status LikelihoodField::build(const ObstacleMap& map, const BeamModel& model) {
  width_ = height_ = 0;
  if (!(model.sigma_hit_m > 0.0) || !(model.z_hit >= 0.0) || !(model.z_rand > 0.0) ||
      !(model.max_range_m > 0.0) || !(model.max_distance_m > 0.0) ||
      model.max_distance_m > kStepM * (kLevels - 1)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "likelihood field: sigma_hit, z_rand and the ranges must be positive "
                            "and max_distance at most %.2f m",
                            kStepM * (kLevels - 1));
  }
  if (map.width() == 0 || map.height() == 0) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "likelihood field: no map");
  }
  // Coarse maps (the paper's 0.75 m grid) are cut into cells of about kFineM, so that a wall's
  // distance is measured to its face, not to its pixel's centre half a pixel behind it.
  std::size_t k =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(map.resolution_m() / kFineM)));
  if (map.resolution_m() <= 2.0 * kFineM) k = 1;
  while (k > 1 && map.width() * k * map.height() * k > ObstacleMap::kMaxPixels) --k;
  const std::size_t w = map.width() * k, h = map.height() * k;
  if (w * h > ObstacleMap::kMaxPixels) {
    return hal::Error::make(hal::ErrorCode::kCapacity,
                            "likelihood field: a map of %u x %u pixels is too large", map.width(),
                            map.height());
  }
  const double cell_m = map.resolution_m() / static_cast<double>(k);
  // The seeds are the faces of what is not free: occupied or unknown cells beside a free one. A
  // beam ends on a face; measured to any occupied cell, a pose that puts the beams inside a thick
  // wall (the paper's grid is walls three cells deep) would fit as well as the true one. Unknown
  // space bordering free space is where the mapping lidar's beams stopped or never went: a
  // doorway into a room never entered, glass, the edge of what was mapped. A beam that ends there
  // now is no evidence against the pose, as AMCL's occupied-only field would count it.
  const auto occupied = [&](std::size_t i, std::size_t j) {
    return map.state(static_cast<std::uint32_t>(i / k), static_cast<std::uint32_t>(j / k)) !=
           PixelState::kFree;
  };
  std::vector<double> grid(w * h);
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t i = 0; i < w; ++i) {
      const bool face =
          occupied(i, j) && ((i > 0 && !occupied(i - 1, j)) || (i + 1 < w && !occupied(i + 1, j)) ||
                             (j > 0 && !occupied(i, j - 1)) || (j + 1 < h && !occupied(i, j + 1)));
      grid[j * w + i] = face ? 0.0 : kNoSeed;
    }
  }
  squared_distance_transform(w, h, grid);
  far_level_ = static_cast<std::uint8_t>(std::lround(model.max_distance_m / kStepM));
  // From a cell's centre to the face, half a seed cell nearer than the seed's centre.
  for (std::size_t c = 0; c < w * h; ++c) {
    const double d_m = std::max(0.0, (std::sqrt(grid[c]) - 0.5) * cell_m);
    distance_cm_[c] =
        static_cast<std::uint8_t>(std::min<double>(far_level_, std::lround(d_m / kStepM)));
  }
  const double norm = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * model.sigma_hit_m);
  for (std::uint32_t level = 0; level < kLevels; ++level) {
    const double d = kStepM * std::min<std::uint32_t>(level, far_level_);
    const double hit = norm * std::exp(-0.5 * d * d / (model.sigma_hit_m * model.sigma_hit_m));
    log_table_[level] = std::log(model.z_hit * hit + model.z_rand / model.max_range_m);
  }
  width_ = static_cast<std::uint32_t>(w);
  height_ = static_cast<std::uint32_t>(h);
  origin_x_m_ = map.origin_x_m();
  origin_y_m_ = map.origin_y_m();
  inverse_resolution_ = 1.0 / cell_m;
  return hal::Status::success();
}

}  // namespace socnav::planner
