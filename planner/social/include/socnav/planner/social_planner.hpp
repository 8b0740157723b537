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
#include "socnav/planner/cell_frame.hpp"
#include "socnav/planner/continuous_social_strategy.hpp"
#include "socnav/planner/give_way.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/grid_social_strategy.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/social_decision.hpp"
#include "socnav/planner/social_planner_config.hpp"
#include "socnav/planner/walker_guard.hpp"

namespace socnav::planner {

class SocialPlanner {
 public:
  // The most tracked people build_belief looks through (the tracker's capacity).
  static constexpr std::size_t kMaxTrackedPeople = 48;

  hal::Status init(const SocialPlannerConfig& config);
  void reset();

  // belief: the scenarios from the tracked people (the tracker's confirmed tracks, in its
  // order, with their awareness), for the robot at `pose` on `path`, in the model's cells of
  // `frame` (`path_version` changes when the path does; a frame of 0 m cells: no map).
  // `world_now_ns` is the cycle's time, for the belief's prediction.
  void build_belief(const CellFrame& frame, std::span<const GridCell> path,
                    std::uint32_t path_version, const hal::Odometry& pose,
                    std::span<const PersonReport> people, hal::TimeNs world_now_ns);
  // A new smoothed path (`path_version`), for the continuous variant: sampled every 0.1 m with the
  // room `map` leaves beside it (the map is kept, for the give-way step's check of its way; it
  // must outlive the planner's use of it). Called by the plan stage (its budget pays for the map
  // checks, which grow with the path's length); until then the variant has no path and waits.
  void prepare_path(const SmoothPath& smooth, const ObstacleMap& map, std::uint32_t path_version);
  std::uint32_t prepared_path_version() const { return prepared_version_; }
  // plan: Go, Wait or Avoid, searching until `deadline_ns` on `clock`. `held` says the last Go
  // was not carried out (the protective field stopped the base): it counts as waiting. With
  // `replay_cut` (a replay of a recorded search) the search stops where that one stopped.
  SocialDecision decide(const hal::Clock& clock, hal::TimeNs deadline_ns, hal::TimeNs world_now_ns,
                        bool held = false, const despot::SearchCut* replay_cut = nullptr);

  const SocialPlannerConfig& config() const { return config_; }
  bool continuous() const { return config_.continuous; }
  const PeopleBelief& belief() const { return *belief_; }
  std::uint64_t belief_redraws() const { return belief_ != nullptr ? belief_->depletions() : 0; }
  const PeopleBelief::UpdateStats& last_belief_update() const { return belief_stats_; }
  // The belief's and the solver's generator, for the flight recorder's digest.
  const hal::Random& random() const { return rng_; }

 private:
  SocialPlannerConfig config_;
  // The model's part, chosen at init: the paper's grid POMDP, or the continuous variant.
  GridSocialStrategy grid_;
  ContinuousSocialStrategy continuous_;
  SocialStrategy* strategy_ = nullptr;
  std::unique_ptr<PeopleBelief> belief_;
  std::unique_ptr<PeopleBelief::Hypothesis[]> drawn_;
  PeopleBelief::UpdateStats belief_stats_;
  hal::TimeNs belief_time_ns_ = -1;
  std::uint32_t prepared_version_ = 0xFFFFFFFF;  // the path prepare_path last saw
  std::uint32_t scenario_count_ = 0;
  // The belief's and the solver's randomness: reseeded by reset(), so that a run repeats alone
  // exactly as it ran after others.
  static constexpr std::uint64_t kSeed = 0x50C1A1;
  hal::Random rng_{kSeed};
  bool have_path_ = false;
  hal::TimeNs waiting_since_ns_ = -1;
  int step_heading_ = -1;  // the give-way step under way (give_way.hpp), -1: none
  std::uint32_t people_ = 0;
  std::array<PersonReport, PeopleBelief::kMaxPeople> reports_{};  // this cycle's, nearest first
  BaseMotion base_;
  const ObstacleMap* map_ = nullptr;  // from prepare_path
};

}  // namespace socnav::planner
