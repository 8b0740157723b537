#pragma once
// The likelihood-field sensor model (Probabilistic Robotics, section 6.4): a beam's end point is
// likely in the measure that it lies near a wall of the map. Each cell keeps its distance to the
// nearest face of what is not free (an occupied or unknown pixel beside a free one; an exact
// distance transform at map set, in centimetres up to `max_distance_m`), and a table turns that
// distance into the log of the mixture z_hit * N(d; 0, sigma_hit) + z_rand / z_max. Fixed memory:
// one byte a cell, sized for the largest map.
#include <array>
#include <cstdint>

#include "socnav/hal/result.hpp"
#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {

struct BeamModel {
  double sigma_hit_m = 0.2;
  double z_hit = 0.95;
  double z_rand = 0.05;
  double max_range_m = 20.0;    // z_max: the random term spreads over the sensor's range
  double max_distance_m = 2.0;  // farther from any wall counts as this far (AMCL's max_occ_dist)
};

class LikelihoodField {
 public:
  static constexpr double kStepM = 0.01;  // the stored distances' unit
  static constexpr std::uint32_t kLevels = 256;
  static constexpr double kFineM = 0.05;  // the cells a coarse map is cut into

  // From `map`'s occupied pixels. Initialisation only: the distance transform uses heap scratch.
  hal::Status build(const ObstacleMap& map, const BeamModel& model);
  bool built() const { return width_ > 0; }

  // The log-likelihood of a beam ending at (x, y); off the map, that of the farthest distance.
  double log_likelihood(double x_m, double y_m) const { return log_table_[level_at(x_m, y_m)]; }
  // The distance to the nearest face, as stored (in whole centimetres, capped at max_distance_m).
  double distance_m(double x_m, double y_m) const { return kStepM * level_at(x_m, y_m); }
  // The side of the cells the distances are kept for (the map's pixel, or a cut of it).
  double cell_m() const { return 1.0 / inverse_resolution_; }
  // The lowest log-likelihood a beam can have: a beam far from every wall.
  double floor_log_likelihood() const { return log_table_[kLevels - 1]; }

 private:
  // The stored distance at (x, y) in centimetres; off the map, the farthest.
  std::uint8_t level_at(double x_m, double y_m) const {
    const double gx = (x_m - origin_x_m_) * inverse_resolution_;
    const double gy = (y_m - origin_y_m_) * inverse_resolution_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_)) return far_level_;
    return distance_cm_[static_cast<std::size_t>(gy) * width_ + static_cast<std::size_t>(gx)];
  }

  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double inverse_resolution_ = 1.0;
  std::uint8_t far_level_ = kLevels - 1;
  std::array<double, kLevels> log_table_{};
  std::array<std::uint8_t, ObstacleMap::kMaxPixels> distance_cm_{};
};

}  // namespace socnav::planner
