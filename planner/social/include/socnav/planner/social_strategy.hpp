#pragma once
// What differs between the social planner's two models, as one interface: how the belief's draws
// become DESPOT scenarios for the robot on its path, and how the model's chosen action becomes a
// decision. The grid strategy is the paper's POMDP (Go, Wait on 0.75 m cells); the continuous
// one plans in metres (Go, Slow, Wait, side-steps within the room the map leaves). The planner
// around them (belief, walker guard, block time and Avoid) is the same for both.
#include <cstdint>
#include <span>

#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/cell_frame.hpp"
#include "socnav/planner/despot/despot_solver.hpp"
#include "socnav/planner/grid_cell.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/path_smoother.hpp"
#include "socnav/planner/people_belief.hpp"
#include "socnav/planner/social_decision.hpp"

namespace socnav::planner {

// How long a search may run: exactly `max_trials` trials (no clock: the same decisions on any
// machine), or until `deadline_ns` on `clock`.
struct SearchBudget {
  const hal::Clock* clock = nullptr;
  hal::TimeNs deadline_ns = 0;
  std::uint32_t max_trials = 0;
  // A replay: the recorded search's cut stands in for the clock and the deadline.
  const despot::SearchCut* cut = nullptr;
};

class SocialStrategy {
 public:
  virtual ~SocialStrategy() = default;
  virtual void reset() = 0;
  // A new smoothed path (`path_version`), from the plan stage's budget.
  virtual void prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                            std::uint32_t path_version) = 0;
  // The scenarios for the robot at `pose` on the grid `path` (`plan_id` changes with it), from
  // the belief's draws. False when the model has no path to plan on (the decision is then Wait).
  virtual bool build_scenarios(const CellFrame& frame, std::span<const GridCell> path,
                               std::uint32_t plan_id, const hal::Odometry& pose,
                               std::span<const PeopleBelief::Hypothesis> drawn) = 0;
  // Searches the built scenarios and fills `d`'s action (and speed and offset). False when there
  // was no time to search (the decision is then Wait).
  virtual bool decide(const SearchBudget& budget, hal::Random& rng, SocialDecision& d) = 0;
};

// One search of `solver` on `scenarios`; the chosen action, or -1 when the deadline left no time.
template <typename Model>
int search_action(despot::Solver<Model>& solver, std::span<const typename Model::State> scenarios,
                  const SearchBudget& budget, hal::Random& rng, SocialDecision& d) {
  despot::SearchLimits limits;
  if (budget.max_trials > 0) {
    // The executive's deadline still guards the cycle.
    limits.max_trials = budget.max_trials;
  } else if (budget.cut != nullptr) {
    limits.cut = budget.cut;
  } else {
    limits.clock = budget.clock;
    limits.deadline_ns = budget.deadline_ns;
  }
  despot::SearchStats stats;
  const auto chosen = solver.search(scenarios, rng.next_u64(), limits, stats);
  d.trials = stats.trials;
  d.deadline_reached = stats.deadline_reached;
  d.cut = stats.cut();
  d.tree_vnodes = stats.vnodes;
  d.tree_qnodes = stats.qnodes;
  d.tree_particles = stats.tree_particles;
  // No time for a single trial. (A search that closed its gap at once has its answer, deadline
  // or not: only the deadline's own stop counts, which a replay's cut repeats.)
  if (stats.trials == 0 && stats.deadline_reached) return -1;
  return chosen.action;
}

}  // namespace socnav::planner
