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
  const std::size_t w = map.width(), h = map.height();
  if (w == 0 || h == 0) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "likelihood field: no map");
  }
  std::vector<double> grid(w * h);
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t i = 0; i < w; ++i) {
      const bool occupied = map.state(static_cast<std::uint32_t>(i),
                                      static_cast<std::uint32_t>(j)) == PixelState::kOccupied;
      grid[j * w + i] = occupied ? 0.0 : kNoSeed;
    }
  }
  squared_distance_transform(w, h, grid);
  far_level_ = static_cast<std::uint8_t>(std::lround(model.max_distance_m / kStepM));
  for (std::size_t k = 0; k < w * h; ++k) {
    const double d_m = std::sqrt(grid[k]) * map.resolution_m();
    distance_cm_[k] =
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
  inverse_resolution_ = 1.0 / map.resolution_m();
  return hal::Status::success();
}

double LikelihoodField::distance_m(double x_m, double y_m) const {
  const double gx = (x_m - origin_x_m_) * inverse_resolution_;
  const double gy = (y_m - origin_y_m_) * inverse_resolution_;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_)) return kStepM * far_level_;
  const std::size_t i = static_cast<std::size_t>(gx), j = static_cast<std::size_t>(gy);
  return kStepM * distance_cm_[j * width_ + i];
}

}  // namespace socnav::planner
