#pragma once
// The global planner of the paper (section III-B, Algorithm 1): the optimal policy of every free
// cell towards a goal, as the fixed point of the Bellman equation on the 8-connected grid
//   V(s) = min_a [ c(a) + sum_s' T(s, a, s') V(s') ],  V(goal) = 0,
// with c = 1 for straight and sqrt 2 for diagonal moves (costs are the reward's negation, in
// cells).
//
// How the fixed point is reached, fast:
// - Deterministic moves: Bellman backups in Dijkstra order (from the goal outwards, each cell
//   backed up once its best successor is final). With positive costs this ordering reaches the
//   fixed point in one pass, O(N log N), instead of the O(N) sweeps of plain value iteration,
//   whose count grows with how winding the paths are. A final sweep extracts the policy and
//   measures the Bellman residual: Algorithm 1's convergence test, which holds to rounding.
// - With slip (a move ends one direction to either side with the slip probability, and a blocked
//   outcome leaves the robot where it was): in-place Gauss-Seidel sweeps in alternating directions
//   from the deterministic values until max |V_k - V_k-1| < epsilon, exactly Algorithm 1's loop.
//   Starting next to the fixed point, few sweeps are needed.
#include <array>
#include <cstdint>
#include <limits>

#include "socnav/hal/result.hpp"
#include "socnav/planner/grid_cell.hpp"
#include "socnav/planner/indexed_heap.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

struct MdpOptions {
  double slip_probability = 0.0;  // 0: deterministic moves; at most 0.5
  double epsilon = 1e-9;          // convergence threshold on the values, in cells
  std::uint32_t max_sweeps = 10'000;
};

struct MdpStats {
  std::uint32_t sweeps = 0;  // Gauss-Seidel sweeps (0 for the deterministic pass)
  double residual = 0.0;     // max |Bellman backup - V| at the end
  std::uint32_t reachable_cells = 0;
  bool converged = false;
};

class MdpPlanner {
 public:
  static constexpr std::uint32_t kMaxCells = PlanningGrid::kMaxCells;
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  // Solves for `goal` on `grid` as it stands, people included. The goal must be a free cell.
  hal::Status solve(const PlanningGrid& grid, GridCell goal, const MdpOptions& options);

  double value(GridCell c) const { return value_[index(c)]; }
  std::uint8_t action(GridCell c) const { return policy_[index(c)]; }
  bool reachable(GridCell c) const { return value_[index(c)] < kUnreachable; }
  GridCell goal() const { return goal_; }
  const MdpStats& stats() const { return stats_; }
  const MdpOptions& options() const { return options_; }

 private:
  std::uint32_t index(GridCell c) const {
    return static_cast<std::uint32_t>(c.j) * width_ + static_cast<std::uint32_t>(c.i);
  }
  void backup_in_dijkstra_order(const PlanningGrid& grid);
  // One Bellman backup of cell k: the best expected cost and its move (kNoMove if none).
  double backup(const PlanningGrid& grid, std::uint32_t k, std::uint8_t& best_move) const;
  // Expected cost of move m from cell c, with slip; kUnreachable when m is not allowed.
  double action_cost(const PlanningGrid& grid, GridCell c, std::size_t m) const;
  void sweep_until_converged(const PlanningGrid& grid);
  void extract_policy(const PlanningGrid& grid);

  std::uint32_t width_ = 0;
  std::uint32_t cells_ = 0;
  GridCell goal_;
  MdpOptions options_;
  MdpStats stats_;
  std::array<double, kMaxCells> value_{};
  std::array<std::uint8_t, kMaxCells> policy_{};
  // The cells in the order their values became final: the reachable ones, for the policy pass.
  std::array<std::uint32_t, kMaxCells> order_{};
  IndexedHeap<kMaxCells> heap_;
};

}  // namespace socnav::planner
