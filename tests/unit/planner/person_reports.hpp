#pragma once
// A person as the tracker reports them to the planner: 10 cm position spread, 0.1 m/s velocity
// spread.
#include <cstdint>

#include "socnav/planner/people_belief.hpp"

namespace socnav::planner {

inline PersonReport report(std::uint32_t id, double x, double y, double vx, double vy, bool aware) {
  PersonReport r;
  r.id = id;
  r.x_m = x;
  r.y_m = y;
  r.vx_mps = vx;
  r.vy_mps = vy;
  r.pos_xx = r.pos_yy = 0.01;
  r.vel_xx = r.vel_yy = 0.01;
  r.aware = aware;
  return r;
}

}  // namespace socnav::planner
