#pragma once
// The odometry motion model (Thrun, Burgard and Fox, Probabilistic Robotics, 2005, section 5.4):
// the base's motion between two odometry readings taken as a first turn, a straight line and a
// second turn, each sampled with noise that grows with the turns and the distance (alpha1 to
// alpha4, the terms nav2's AMCL names the same).
#include "socnav/hal/random.hpp"
#include "socnav/planner/planar_pose.hpp"

namespace socnav::planner {

struct MotionNoise {
  double alpha1 = 0.2;  // turn noise per turn (rad^2 per rad^2)
  double alpha2 = 0.2;  // turn noise per distance (rad^2 per m^2)
  double alpha3 = 0.2;  // distance noise per distance (m^2 per m^2)
  double alpha4 = 0.2;  // distance noise per turn (m^2 per rad^2)
};

// The motion between two odometry poses, as the model's three parameters.
struct OdometryStep {
  double rot1_rad = 0.0;
  double trans_m = 0.0;
  double rot2_rad = 0.0;

  // A move shorter than this has no direction of its own: it is all turn (rot1 = 0).
  static constexpr double kNoDirectionM = 0.01;
  static OdometryStep between(const PlanarPose& from, const PlanarPose& to);
  // The pose this step, without noise, takes `pose` to.
  PlanarPose applied_to(const PlanarPose& pose) const;
};

// The variances of the three sampled parameters (the book's Table 5.6). The base drives backwards
// too: a first turn of nearly pi is a reverse, not a half turn, and adds noise as the small turn
// it is (min(|rot|, pi - |rot|), as AMCL does).
struct StepVariances {
  double rot1 = 0.0, trans = 0.0, rot2 = 0.0;
};
StepVariances step_variances(const OdometryStep& step, const MotionNoise& noise);

// A sample of where a particle at `pose` ends after `step`.
PlanarPose sample_motion(const PlanarPose& pose, const OdometryStep& step,
                         const StepVariances& variances, hal::Random& random);

}  // namespace socnav::planner
