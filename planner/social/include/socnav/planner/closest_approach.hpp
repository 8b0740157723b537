#pragma once
// The least distance between two bodies that each move in a straight line at constant speed over
// the same interval: a step whose two ends are both clear can still pass through someone (a
// walker covers two or three of the 0.75 m cells in the time the robot covers one), and a
// collision during a step is a collision.
#include <algorithm>
#include <cmath>

namespace socnav::planner {

struct Segment2 {
  double x0, y0;  // at the start of the interval
  double x1, y1;  // at its end
};

inline double closest_approach(const Segment2& a, const Segment2& b) {
  // Relative motion: r(f) = r0 + f (r1 - r0), f in [0, 1].
  const double r0x = b.x0 - a.x0, r0y = b.y0 - a.y0;
  const double dx = (b.x1 - a.x1) - r0x, dy = (b.y1 - a.y1) - r0y;
  const double dd = dx * dx + dy * dy;
  const double f = dd > 0.0 ? std::clamp(-(r0x * dx + r0y * dy) / dd, 0.0, 1.0) : 0.0;
  return std::hypot(r0x + f * dx, r0y + f * dy);
}

}  // namespace socnav::planner
