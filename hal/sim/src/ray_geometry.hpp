#pragma once
// Ray geometry shared by the simulated sensors.
#include <cmath>

namespace socnav::hal::sim {

// Distance along the unit ray (sx, sy) + t (dx, dy) to the circle of radius r at (cx, cy), or a
// negative value when the ray misses it or starts inside it.
inline double ray_circle_distance(double sx, double sy, double dx, double dy, double cx, double cy,
                                  double r) {
  const double ox = cx - sx;
  const double oy = cy - sy;
  const double along = ox * dx + oy * dy;
  const double off2 = ox * ox + oy * oy - along * along;
  const double r2 = r * r;
  if (along <= 0.0 || off2 > r2) return -1.0;
  const double t = along - std::sqrt(r2 - off2);
  return t > 0.0 ? t : -1.0;
}

// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  return std::remainder(a, 2.0 * 3.14159265358979323846);
}

}  // namespace socnav::hal::sim
