#include "socnav/planner/passage.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {
namespace {

constexpr double kStepM = 0.05;

// How far from (x, y) along (dx, dy) the map stays free, at most `max_m`: to half way between
// the last free sample and the first blocked one.
double free_run(const ObstacleMap& map, double x_m, double y_m, double dx, double dy,
                double max_m) {
  const int samples = static_cast<int>(std::ceil(max_m / kStepM));
  for (int k = 1; k <= samples; ++k) {
    const double run = k * kStepM;
    if (map.obstacle_near(x_m + run * dx, y_m + run * dy, 0.0))
      return std::min(max_m, run - kStepM / 2.0);
  }
  return max_m;
}

}  // namespace

double free_width_across(const ObstacleMap& map, double x_m, double y_m, double heading_rad,
                         double max_m) {
  const double lx = -std::sin(heading_rad), ly = std::cos(heading_rad);  // to the left
  const double left = free_run(map, x_m, y_m, lx, ly, max_m);
  return left + free_run(map, x_m, y_m, -lx, -ly, max_m - left);
}

bool in_passage(const ObstacleMap& map, double x_m, double y_m, double heading_rad, double width_m,
                double reach_m) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  constexpr int kSections = 5;  // across the base, and at quarters of the reach either way
  for (int k = -kSections / 2; k <= kSections / 2; ++k) {
    const double along = reach_m * k / (kSections / 2);
    const double x = x_m + along * c, y = y_m + along * s;
    if (free_width_across(map, x, y, heading_rad, width_m + kStepM) < width_m) return true;
  }
  return false;
}

}  // namespace socnav::planner
