#pragma once
// The kinematics of the HSR's twin-caster base (Wada 2009): two driven wheels on an axle that
// trails the roll (steer) axis by the caster offset s, the pair turned about that axis by the
// roll joint at angle phi from the body's x axis. The body point on the roll axis moves, in the
// caster's frame, forward at r (wR + wL) / 2 and sideways at s times the caster's turn rate,
// r (wR - wL) / w; turned by phi into the body frame:
//   vx = (r cos(phi) / 2 - r s sin(phi) / w) wR + (r cos(phi) / 2 + r s sin(phi) / w) wL
//   vy = (r sin(phi) / 2 + r s cos(phi) / w) wR + (r sin(phi) / 2 - r s cos(phi) / w) wL
//   omega = r (wR - wL) / w - phi_dot
// (the body turns at the caster's rate less the roll joint's). Any body twist is reachable at
// any phi (the base is holonomic) as long as s is not zero.
namespace socnav::drivers::base {

struct TwinCasterGeometry {
  // The published HSR-B model (base_v3).
  double wheel_radius_m = 0.0445;
  double caster_offset_m = 0.110;
  double tread_m = 0.266;
  double wheel_limit_radps = 20.8;
  double roll_limit_radps = 2.5;
};

struct BodyTwist {
  double vx_mps = 0.0, vy_mps = 0.0;  // the roll axis's point, in the body frame
  double omega_radps = 0.0;
};

struct JointRates {
  double right_radps = 0.0, left_radps = 0.0;  // wheels, forward positive
  double roll_radps = 0.0;                     // phi_dot
};

// The joint rates that give `twist` with the casters at `phi_rad`.
JointRates joint_rates(const TwinCasterGeometry& g, const BodyTwist& twist, double phi_rad);
// The body twist that `rates` give with the casters at `phi_rad` (odometry).
BodyTwist body_twist(const TwinCasterGeometry& g, const JointRates& rates, double phi_rad);
// `twist` scaled down as a whole, keeping its direction, until no joint exceeds its limit.
BodyTwist saturate(const TwinCasterGeometry& g, const BodyTwist& twist, double phi_rad);

}  // namespace socnav::drivers::base
