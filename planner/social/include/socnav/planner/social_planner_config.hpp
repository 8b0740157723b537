#pragma once
// The social planner's settings, from the configuration's planner.* keys.
#include <cstdint>

#include "socnav/hal/hsr.hpp"
#include "socnav/planner/continuous_social_model.hpp"
#include "socnav/planner/give_way.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/social_model.hpp"
#include "socnav/planner/walker_guard.hpp"

namespace socnav::planner {

struct SocialPlannerConfig {
  SocialModelConfig model;
  std::uint32_t scenarios = 100;  // K, the authors' prototype
  std::uint32_t search_depth = 90;
  double robot_speed_mps = hal::hsr::kMaxSpeedMps;  // one step = one cell at this speed
  double robot_radius_m = hal::hsr::kBaseRadiusM;
  double block_time_s = 5.0;  // waiting this long leads to Avoid
  // The model's Wait within passage_reach_m of a passage narrower than this is Go on through
  // (0: never); the walker guard and give-way still judge it.
  double passage_width_m = 1.8;
  double passage_reach_m = 0.5;
  std::uint32_t max_trials =
      0;  // N: exactly N trials per decision, no clock; 0: the deadline decides
  bool split_rollouts = false;  // the default policy's rollouts split by observation
  std::uint32_t max_vnodes = 60'000;
  std::uint32_t max_tree_particles = 400'000;
  PeopleBeliefConfig belief;
  WalkerGuardConfig walker_guard;
  GiveWayConfig give_way;
  // The continuous-position variant (metres; Go, Slow, Wait, side-steps) instead of the grid.
  bool continuous = false;
  ContinuousModelConfig continuous_model;
};

}  // namespace socnav::planner
