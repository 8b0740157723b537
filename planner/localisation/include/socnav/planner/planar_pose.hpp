#pragma once
// A pose in the map's plane, as the localiser estimates it. The planner's own type, so that the
// localiser needs nothing from perception/.
#include <cmath>
#include <numbers>

namespace socnav::planner {

struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// An angle in (-pi, pi].
inline double wrap_angle(double rad) {
  return std::remainder(rad, 2.0 * std::numbers::pi);
}

}  // namespace socnav::planner
