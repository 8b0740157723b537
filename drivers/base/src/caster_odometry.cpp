#include "socnav/drivers/base/caster_odometry.hpp"

#include <cmath>
#include <numbers>

namespace socnav::drivers::base {
namespace {

// The change of a wrapping counter: unsigned subtraction is modular, and the result read back
// as signed is the short way round.
double delta(std::int32_t now, std::int32_t before) {
  return static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(now) -
                                                       static_cast<std::uint32_t>(before)));
}

}  // namespace

void CasterOdometry::reset(const TwinCasterGeometry& geometry, double counts_per_rad) {
  *this = CasterOdometry{};
  geometry_ = geometry;
  counts_per_rad_ = counts_per_rad;
}

void CasterOdometry::add(const JointCounts& p, const JointCounts& v, hal::TimeNs sample_ns) {
  rates_ = {v.right / counts_per_rad_, v.left / counts_per_rad_, v.roll / counts_per_rad_};
  if (!started_) {
    phi_rad_ = std::remainder(p.roll / counts_per_rad_, 2.0 * std::numbers::pi);
  } else if (rebase_) {
    rebase_ = false;
  } else {
    const JointRates turned{delta(p.right, last_.right) / counts_per_rad_,
                            delta(p.left, last_.left) / counts_per_rad_,
                            delta(p.roll, last_.roll) / counts_per_rad_};
    // body_twist is linear in the rates: given the angles turned, it gives the displacement.
    const BodyTwist moved = body_twist(geometry_, turned, phi_rad_ + 0.5 * turned.roll_radps);
    const double heading = yaw_rad_ + 0.5 * moved.omega_radps;
    x_m_ += std::cos(heading) * moved.vx_mps - std::sin(heading) * moved.vy_mps;
    y_m_ += std::sin(heading) * moved.vx_mps + std::cos(heading) * moved.vy_mps;
    yaw_rad_ = std::remainder(yaw_rad_ + moved.omega_radps, 2.0 * std::numbers::pi);
    phi_rad_ = std::remainder(phi_rad_ + turned.roll_radps, 2.0 * std::numbers::pi);
  }
  twist_ = body_twist(geometry_, rates_, phi_rad_);
  last_ = p;
  started_ = true;
  sample_ns_ = sample_ns;
  ++samples_;
}

hal::Odometry CasterOdometry::at(hal::TimeNs now_ns) const {
  hal::Odometry o;
  o.stamp_ns = now_ns;
  o.sequence = samples_;
  const double dt = now_ns > sample_ns_ ? hal::ns_to_s(now_ns - sample_ns_) : 0.0;
  const double turn = twist_.omega_radps * dt;
  const double heading = yaw_rad_ + 0.5 * turn;
  o.x_m = x_m_ + (std::cos(heading) * twist_.vx_mps - std::sin(heading) * twist_.vy_mps) * dt;
  o.y_m = y_m_ + (std::sin(heading) * twist_.vx_mps + std::cos(heading) * twist_.vy_mps) * dt;
  o.yaw_rad = std::remainder(yaw_rad_ + turn, 2.0 * std::numbers::pi);
  o.vx_mps = static_cast<float>(twist_.vx_mps);
  o.vy_mps = static_cast<float>(twist_.vy_mps);
  o.wz_radps = static_cast<float>(twist_.omega_radps);
  return o;
}

}  // namespace socnav::drivers::base
