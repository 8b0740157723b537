#include "socnav/planner/odometry_motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {
namespace {

// A turn's size for its noise: a reverse's first turn of about pi counts as the small turn it is.
double turn_size(double rot_rad) {
  const double a = std::fabs(wrap_angle(rot_rad));
  return std::min(a, std::numbers::pi - a);
}

}  // namespace

OdometryStep OdometryStep::between(const PlanarPose& from, const PlanarPose& to) {
  OdometryStep step;
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  step.trans_m = std::hypot(dx, dy);
  step.rot1_rad =
      step.trans_m < kNoDirectionM ? 0.0 : wrap_angle(std::atan2(dy, dx) - from.yaw_rad);
  step.rot2_rad = wrap_angle(to.yaw_rad - from.yaw_rad - step.rot1_rad);
  return step;
}

PlanarPose OdometryStep::applied_to(const PlanarPose& pose) const {
  const double heading = pose.yaw_rad + rot1_rad;
  return {pose.x_m + trans_m * std::cos(heading), pose.y_m + trans_m * std::sin(heading),
          wrap_angle(heading + rot2_rad)};
}

StepVariances step_variances(const OdometryStep& step, const MotionNoise& noise) {
  const double r1 = turn_size(step.rot1_rad), r2 = turn_size(step.rot2_rad), t = step.trans_m;
  return {noise.alpha1 * r1 * r1 + noise.alpha2 * t * t,
          noise.alpha3 * t * t + noise.alpha4 * (r1 * r1 + r2 * r2),
          noise.alpha1 * r2 * r2 + noise.alpha2 * t * t};
}

PlanarPose sample_motion(const PlanarPose& pose, const OdometryStep& step,
                         const StepVariances& variances, hal::Random& random) {
  OdometryStep noisy;
  noisy.rot1_rad = step.rot1_rad - std::sqrt(variances.rot1) * random.normal();
  noisy.trans_m = step.trans_m - std::sqrt(variances.trans) * random.normal();
  noisy.rot2_rad = step.rot2_rad - std::sqrt(variances.rot2) * random.normal();
  return noisy.applied_to(pose);
}

OmniStepVariances omni_step_variances(const OdometryStep& step, const MotionNoise& noise) {
  const double turn = wrap_angle(step.rot1_rad + step.rot2_rad), t = step.trans_m;
  const double from_turn = noise.alpha4 * turn * turn;
  return {noise.alpha3 * t * t + from_turn, noise.alpha5 * t * t + from_turn,
          noise.alpha1 * turn * turn + noise.alpha2 * t * t};
}

PlanarPose sample_omni_motion(const PlanarPose& pose, const OdometryStep& step,
                              const OmniStepVariances& variances, hal::Random& random) {
  const double along = step.trans_m - std::sqrt(variances.along) * random.normal();
  const double across = std::sqrt(variances.across) * random.normal();
  const double turn =
      wrap_angle(step.rot1_rad + step.rot2_rad) - std::sqrt(variances.turn) * random.normal();
  const double direction = pose.yaw_rad + step.rot1_rad;
  const double c = std::cos(direction), s = std::sin(direction);
  return {pose.x_m + along * c - across * s, pose.y_m + along * s + across * c,
          wrap_angle(pose.yaw_rad + turn)};
}

}  // namespace socnav::planner
