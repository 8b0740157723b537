#pragma once
// The social local planner in the loop. Each cycle the `belief` stage corrects the particle
// belief over the people (planner/people_belief.hpp, K_b = 5000) with the tracks of the nearest
// people in the 10 x 10 window and each one's awareness G, and draws from it the scenarios DESPOT
// plans from: the robot's index on the grid path, and per person the cell of its position, its
// course in cells per step (its velocity over one step's time: a cell at the robot's speed) and
// its awareness.
// The `plan` stage searches with what is left of the cycle minus the margin and chooses Go or
// Wait; after waiting for `block_time_s` the executive takes Avoid: the global path is replanned
// round the people. Anything wrong (no path, no time, an empty belief) gives Wait, never a blind
// Go. Storage is fixed at init (the solver's pools).
#include <cstdint>
#include <memory>
#include <span>

#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/hsr.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/continuous_social_model.hpp"
#include "socnav/planner/despot/despot_solver.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/planning_grid.hpp"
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
  std::uint32_t max_trials =
      0;  // N: exactly N trials per decision, no clock; 0: the deadline decides
  bool split_rollouts = false;  // the default policy's rollouts split by observation
  std::uint32_t max_vnodes = 60'000;
  std::uint32_t max_tree_particles = 400'000;
  PeopleBeliefConfig belief;
  WalkerGuardConfig walker_guard;
  // The continuous-position variant (metres; Go, Slow, Wait, side-steps) instead of the grid.
  bool continuous = false;
  ContinuousModelConfig continuous_model;
};

enum class SocialAction : std::uint8_t { kGo, kWait, kAvoid, kSlow, kSideLeft, kSideRight };
inline constexpr int kSocialActionCount = 6;
const char* to_string(SocialAction action);

struct SocialDecision {
  SocialAction action = SocialAction::kWait;
  std::uint32_t trials = 0;
  std::uint32_t people = 0;  // in the window, planned for
  bool deadline_reached = false;
  bool no_path = false;
  bool walker_guard_held = false;  // the model's Go (or Slow, or a side-step) held: a walker's way
  // For the control stage (continuous variant): share of full speed, offset to the path's left.
  double speed_scale = 1.0;
  double lateral_offset_m = 0.0;
};

class SocialPlanner {
 public:
  // The most tracked people build_belief looks through (the tracker's capacity).
  static constexpr std::size_t kMaxTrackedPeople = 48;

  hal::Status init(const SocialPlannerConfig& config);
  void reset();

  // belief: the scenarios from the tracked people (the tracker's confirmed tracks, in its
  // order, with their awareness), for the robot at `pose` on `path` (`path_version` changes when
  // the path does). `world_now_ns` is the cycle's time, for the belief's prediction.
  void build_belief(const PlanningGrid& grid, std::span<const GridCell> path,
                    std::uint32_t path_version, const hal::Odometry& pose,
                    std::span<const PersonReport> people, hal::TimeNs world_now_ns);
  // A new smoothed path (`path_version`), for the continuous variant: sampled every 0.1 m with the
  // room `map` leaves beside it. Called by the plan stage (its budget pays for the map checks,
  // which grow with the path's length); until then the variant has no path and waits.
  void prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                    std::uint32_t path_version);
  std::uint32_t prepared_path_version() const { return samples_version_; }
  // plan: Go, Wait or Avoid, searching until `deadline_ns` on `clock`. `held` says the last Go
  // was not carried out (the protective field stopped the base): it counts as waiting.
  SocialDecision decide(const hal::Clock& clock, hal::TimeNs deadline_ns, hal::TimeNs world_now_ns,
                        bool held = false);

  const SocialModel& model() const { return *model_; }
  bool continuous() const { return config_.continuous; }
  const PeopleBelief& belief() const { return *belief_; }
  std::uint64_t belief_redraws() const { return belief_ != nullptr ? belief_->depletions() : 0; }
  const PeopleBelief::UpdateStats& last_belief_update() const { return belief_stats_; }
  int path_index() const { return path_index_; }

 private:
  static constexpr std::size_t kMaxSamples = 4096;  // the continuous variant's whole path, 409.6 m

  void build_grid_scenarios(const PlanningGrid& grid);
  void build_continuous_scenarios(std::uint32_t plan_id, const hal::Odometry& pose);
  template <typename Model>
  int search(despot::Solver<Model>& solver,
             std::span<const typename Model::State> scenarios, const hal::Clock& clock,
             hal::TimeNs deadline_ns, SocialDecision& d);

  SocialPlannerConfig config_;
  std::unique_ptr<SocialModel> model_;
  std::unique_ptr<despot::Solver<SocialModel>> solver_;
  std::unique_ptr<SocialModel::State[]> scenarios_;
  std::unique_ptr<PeopleBelief> belief_;
  std::unique_ptr<PeopleBelief::Hypothesis[]> drawn_;
  PeopleBelief::UpdateStats belief_stats_;
  hal::TimeNs belief_time_ns_ = -1;
  std::unique_ptr<ContinuousSocialModel> cmodel_;
  std::unique_ptr<despot::Solver<ContinuousSocialModel>> csolver_;
  std::unique_ptr<ContinuousSocialModel::State[]> cscenarios_;
  std::unique_ptr<ContinuousSocialModel::PathSample[]> samples_;
  std::size_t sample_count_ = 0;
  std::size_t sample_index_ = 0;
  std::uint32_t samples_version_ = 0xFFFFFFFF;  // the path the samples were taken from
  bool fresh_samples_ = false;                  // not yet searched for the robot's place
  double offset_m_ = 0.0;                       // the robot's offset from the path now
  double offset_target_m_ = 0.0;                // the offset asked of the control stage
  std::uint32_t scenario_count_ = 0;
  hal::Random rng_{0x50C1A1};
  std::uint32_t plan_id_ = 0xFFFFFFFF;
  int path_index_ = 0;
  bool have_path_ = false;
  hal::TimeNs waiting_since_ns_ = -1;
  std::uint32_t people_ = 0;
  std::array<PersonReport, PeopleBelief::kMaxPeople>
      reports_{};  // this cycle's, nearest first
  BaseMotion base_;
};

}  // namespace socnav::planner
