#include "socnav/drivers/base/twin_caster.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::drivers::base {

JointRates joint_rates(const TwinCasterGeometry& g, const BodyTwist& t, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double forward = t.vx_mps * c + t.vy_mps * s;  // in the caster frame
  const double caster_rate = (-t.vx_mps * s + t.vy_mps * c) / g.caster_offset_m;  // its turn rate
  const double mean = forward / g.wheel_radius_m;
  const double half_difference = caster_rate * g.tread_m / (2.0 * g.wheel_radius_m);
  return {mean + half_difference, mean - half_difference, caster_rate - t.omega_radps};
}

BodyTwist body_twist(const TwinCasterGeometry& g, const JointRates& q, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double r = g.wheel_radius_m, k = g.wheel_radius_m * g.caster_offset_m / g.tread_m;
  return {(r * c / 2.0 - k * s) * q.right_radps + (r * c / 2.0 + k * s) * q.left_radps,
          (r * s / 2.0 + k * c) * q.right_radps + (r * s / 2.0 - k * c) * q.left_radps,
          r * (q.right_radps - q.left_radps) / g.tread_m - q.roll_radps};
}

BodyTwist saturate(const TwinCasterGeometry& g, const BodyTwist& twist, double phi) {
  // The joint rates are linear in the twist at a given phi: one scale keeps the direction.
  const JointRates q = joint_rates(g, twist, phi);
  const double over = std::max({std::abs(q.right_radps) / g.wheel_limit_radps,
                                std::abs(q.left_radps) / g.wheel_limit_radps,
                                std::abs(q.roll_radps) / g.roll_limit_radps});
  if (!(over > 1.0)) return twist;
  return {twist.vx_mps / over, twist.vy_mps / over, twist.omega_radps / over};
}

}  // namespace socnav::drivers::base
