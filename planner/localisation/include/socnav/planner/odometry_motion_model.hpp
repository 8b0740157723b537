#pragma once
// The odometry motion model (Thrun, Burgard and Fox, Probabilistic Robotics, 2005, section 5.4):
// the base's motion between two odometry readings taken as a first turn, a straight line and a
// second turn, each sampled with noise that grows with the turns and the distance (alpha1 to
// alpha4, the terms nav2's AMCL names the same).
//
// That model is a differential drive's, which goes only where it heads: a side step is two
// quarter turns to it, and its turn terms then spread the particles by decimetres for a step of
// centimetres. An omnidirectional base (the HSR's twin-caster base) steps sideways without
// turning. Its model, as nav2's OmniMotionModel, keeps the step's direction in the base's frame
// and adds noise along it, across it (alpha5) and to the heading's change, all from the distance
// and the turn the odometry read.
#include <cstdint>

#include "socnav/hal/random.hpp"
#include "socnav/planner/planar_pose.hpp"

namespace socnav::planner {

struct MotionNoise {
  double alpha1 = 0.2;  // turn noise per turn (rad^2 per rad^2)
  double alpha2 = 0.2;  // turn noise per distance (rad^2 per m^2)
  double alpha3 = 0.2;  // distance noise per distance (m^2 per m^2)
  double alpha4 = 0.2;  // distance noise per turn (m^2 per rad^2)
  double alpha5 = 0.2;  // omnidirectional: noise across the step per distance (m^2 per m^2)
};

enum class DriveModel : std::uint8_t { kDifferential, kOmnidirectional };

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

// The omnidirectional model's variances: along the step (alpha3 from its length, alpha4 from
// the turn), across it (alpha5 and alpha4) and of the heading's change (alpha1 and alpha2).
struct OmniStepVariances {
  double along = 0.0, across = 0.0, turn = 0.0;
};
OmniStepVariances omni_step_variances(const OdometryStep& step, const MotionNoise& noise);

// A sample of where a particle at `pose` ends after `step` on an omnidirectional base: the step
// goes in the same direction in the particle's frame as in the odometry's.
PlanarPose sample_omni_motion(const PlanarPose& pose, const OdometryStep& step,
                              const OmniStepVariances& variances, hal::Random& random);

}  // namespace socnav::planner
