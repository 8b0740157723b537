#pragma once
// How far the simulated base's odometry strays from the truth: each wheel's odometry reads its
// travel long or short by a fixed scale error (a worn or mis-measured tyre), and slips by a
// random share in each physics step. The world moves by the truth; the base reports what its
// wheels say.
#include "socnav/hal/random.hpp"
#include "socnav/hal/sim/sim_robot.hpp"

namespace socnav::hal::sim {

struct OdometryDrift {
  double right_scale_error = 0.0;  // 0.02: the right wheel's odometry reads 2 % too far
  double left_scale_error = 0.0;
  double noise = 0.0;      // each wheel's relative slip in a physics step, standard deviation
  double tread_m = 0.266;  // between the wheels (the HSR's)

  bool any() const { return right_scale_error != 0.0 || left_scale_error != 0.0 || noise != 0.0; }
  // Each wheel's odometry per metre it really rolled, in this step.
  double right_reading(Random& random) const {
    return 1.0 + right_scale_error + noise * random.normal();
  }
  double left_reading(Random& random) const {
    return 1.0 + left_scale_error + noise * random.normal();
  }
};

// The odometry pose carried from `odometry` by the motion from `from` to `to` (the truth), as
// wheels with `drift` read it: a differential pair, the sideways motion scaled by their mean.
RobotPose drifted_odometry(const RobotPose& odometry, const RobotPose& from, const RobotPose& to,
                           const OdometryDrift& drift, Random& random);

}  // namespace socnav::hal::sim
