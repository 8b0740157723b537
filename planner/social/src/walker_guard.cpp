#include "socnav/planner/walker_guard.hpp"

#include <cmath>

#include "socnav/planner/closest_approach.hpp"

namespace socnav::planner {

bool walker_guard_holds(const BaseMotion& base, std::span<const PersonReport> people,
                        const WalkerGuardConfig& config) {
  if (!config.enabled || base.speed_mps <= 0.0) return false;
  const double t = config.horizon_s;
  const Segment2 going{base.x_m, base.y_m,
                       base.x_m + t * base.speed_mps * std::cos(base.heading_rad),
                       base.y_m + t * base.speed_mps * std::sin(base.heading_rad)};
  const Segment2 standing{base.x_m, base.y_m, base.x_m, base.y_m};
  const double walking2 = config.walking_mps * config.walking_mps;
  for (const PersonReport& p : people) {
    if (p.aware || p.vx_mps * p.vx_mps + p.vy_mps * p.vy_mps < walking2) continue;
    const Segment2 walk{p.x_m, p.y_m, p.x_m + t * p.vx_mps, p.y_m + t * p.vy_mps};
    const double if_going = closest_approach(going, walk);
    if (if_going < config.clearance_m && if_going < closest_approach(standing, walk)) return true;
  }
  return false;
}

}  // namespace socnav::planner
