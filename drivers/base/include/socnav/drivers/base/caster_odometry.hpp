#pragma once
// Odometry of the twin-caster base from its drives' positions, one complete set per SYNC. The
// positions are modular counters (they wrap as i32 does): each step takes their differences,
// never their values, so a wheel may turn for days. A step's motion is the twin-caster twist at
// the steer angle half-way through it, which keeps the error second order in the step.
#include <cstdint>

#include "socnav/drivers/base/twin_caster.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base {

struct JointCounts {
  std::int32_t right = 0, left = 0, roll = 0;
};

// The drives' position unit (encoder counts) per radian of the joint; velocities are counts per
// second, accelerations counts per second squared, as CiA 402's default factor group has them.
inline constexpr double kDefaultCountsPerRad = 10'000.0;

class CasterOdometry {
 public:
  void reset(const TwinCasterGeometry& geometry, double counts_per_rad);
  // The drives' positions and velocities sampled at the SYNC sent at `sample_ns`. The first set
  // only fixes the start (the pose stays at the origin; the steer angle is the roll's count).
  void add(const JointCounts& positions, const JointCounts& velocities, hal::TimeNs sample_ns);

  // A drive that booted again may count from anywhere: the next set only fixes the counts
  // afresh, and the pose and steer angle go on from where they were.
  void rebase() { rebase_ = true; }

  bool started() const { return started_; }
  double steer_rad() const { return phi_rad_; }
  double steer_rate_radps() const { return rates_.roll_radps; }
  const JointRates& rates() const { return rates_; }
  hal::TimeNs sample_ns() const { return sample_ns_; }
  std::uint32_t samples() const { return samples_; }
  // The pose at `now_ns`: the last sample's, carried on at its velocity for the time since (the
  // drives sample at the SYNC, the loop reads a cycle later).
  hal::Odometry at(hal::TimeNs now_ns) const;

 private:
  TwinCasterGeometry geometry_;
  double counts_per_rad_ = kDefaultCountsPerRad;
  bool started_ = false;
  bool rebase_ = false;
  JointCounts last_;
  double phi_rad_ = 0.0;
  double x_m_ = 0.0, y_m_ = 0.0, yaw_rad_ = 0.0;
  JointRates rates_;
  BodyTwist twist_;
  hal::TimeNs sample_ns_ = 0;
  std::uint32_t samples_ = 0;
};

}  // namespace socnav::drivers::base
