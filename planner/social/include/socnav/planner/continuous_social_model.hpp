#pragma once
// The social navigation POMDP in metres, beyond the paper's grid (its stated future work), as a
// DESPOT model. The robot goes along the smoothed global path: its state is the distance s along
// it and a lateral offset d (left positive), bounded by the free room the map leaves on either
// side. People have positions and velocities in metres and an awareness bit.
//   Actions: Go (the full speed for one step), Slow (half of it), Wait, and a side-step to the left
//          or the right (a lateral move of side_step_m at half speed), so the robot can make room
//          for someone who has not seen it instead of only standing in their way.
//   Transitions: each person walks on with their velocity plus Gaussian deviation (a standing one
//          shuffles); an aware person does not step within R_aware of the robot's next position
//          (yields); people who leave the window round the robot are gone.
//   Observations: each person's position relative to the robot, with Gaussian noise, in bins of
//          the window (11 x 11), and the awareness estimate with its error rate; the observation
//          probability integrates the noise over the observed bin.
//   Reward: as the grid model's (goal, collision within rho by awareness, time), the time costs
//          scaled from the grid's step (one cell at the robot's speed) to this model's step, so
//          that a second of waiting costs the same in both; a side-step costs a step and a half.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/hal/hsr.hpp"
#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/social_model.hpp"

namespace socnav::planner {

struct ContinuousModelConfig {
  SocialModelConfig social;                   // weights, radii, observation error rates, discount
  double step_s = 1.5;                        // one decision step
  double speed_mps = hal::hsr::kMaxSpeedMps;  // Go's speed
  double grid_step_s = 0.75 / hal::hsr::kMaxSpeedMps;  // the grid model's step, for time costs
  double side_step_m = 0.35;
  double max_offset_m = 0.75;     // from the path, either side
  double deviation_mps = 0.15;    // a walker's random deviation, per second of the step
  double standing_sigma_m = 0.1;  // a standing person's shuffle per step
  double observe_sigma_m = 0.15;  // the tracker's position noise
  double window_half_m = 3.75;    // the 10 x 10-cell window of 0.75 m
};

class ContinuousSocialModel {
 public:
  static constexpr int kMaxPeople = SocialModel::kMaxPeople;
  static constexpr std::size_t kMaxPath = 1024;   // path samples ahead
  static constexpr double kSampleSpacingM = 0.1;  // 102 m of path at most
  static constexpr int kBins = 11;                // observation bins per axis
  enum Action : int { kGo, kSlow, kWait, kSideLeft, kSideRight, kActionCount };

  using Person = PersonHypothesis;  // the belief's hypotheses are this model's people
  struct State {
    float s_m = 0.0f;  // along the path
    float d_m = 0.0f;  // to its left
    std::array<Person, kMaxPeople> people{};
  };
  struct PathSample {
    float x_m = 0.0f, y_m = 0.0f, heading_rad = 0.0f;
    float room_left_m = 0.0f, room_right_m = 0.0f;  // free lateral room for the robot's centre
  };

  explicit ContinuousSocialModel(const ContinuousModelConfig& config = {});
  // The path ahead of the robot, sampled every kSampleSpacingM from the robot's place on it to the
  // goal (the last sample). Longer paths are cut (their end is then planned as the goal).
  bool set_path(std::span<const PathSample> samples);
  std::size_t path_samples() const { return length_; }
  double path_length_m() const { return length_ == 0 ? 0.0 : (length_ - 1) * kSampleSpacingM; }
  // Where the robot is for (s, d).
  void position(double s_m, double d_m, double& x_m, double& y_m) const;

  int num_actions() const { return kActionCount; }
  double discount() const { return config_.social.discount; }
  bool step(State& s, despot::StepRandom& rng, int action, double& reward,
            despot::Observation& obs) const;
  double observation_probability(const State& s, int action, despot::Observation obs) const;
  State sample_initial(despot::StepRandom& rng) const;
  double upper_bound(const State& s) const;
  int default_action(std::span<const despot::Particle<State>> particles) const;

  // Whether the robot at (s, d) is within rho of a person of `people`.
  bool collides(const State& people, double s_m, double d_m) const;
  const ContinuousModelConfig& config() const { return config_; }

 private:
  const PathSample& sample_at(double s_m) const;
  std::uint8_t encode(double dx, double dy, bool aware) const;
  void advance(int action, double s_m, double d_m, double& next_s, double& next_d) const;

  ContinuousModelConfig config_;
  double bin_m_;
  double time_scale_;
  std::array<PathSample, kMaxPath> path_{};
  std::size_t length_ = 0;
  std::array<double, kMaxPath + 1> upper_by_steps_{};
};

}  // namespace socnav::planner
