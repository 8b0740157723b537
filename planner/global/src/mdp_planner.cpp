#include "socnav/planner/mdp_planner.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {

hal::Status MdpPlanner::solve(const PlanningGrid& grid, GridCell goal, const MdpOptions& options) {
  if (!(options.slip_probability >= 0.0 && options.slip_probability <= 0.5) ||
      !(options.epsilon > 0.0)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "MDP: slip probability %g must be in [0, 0.5], epsilon %g positive",
                            options.slip_probability, options.epsilon);
  }
  if (!grid.contains(goal)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the goal cell (%d, %d) is outside the %ux%u planning grid", goal.i,
                            goal.j, grid.width(), grid.height());
  }
  if (grid.occupancy(goal) != CellOccupancy::kFree) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "the goal cell (%d, %d) is %s",
                            goal.i, goal.j,
                            grid.occupancy(goal) == CellOccupancy::kObstacle
                                ? "an obstacle (or too close to one for the robot)"
                                : "taken by a person");
  }
  width_ = grid.width();
  cells_ = grid.cell_count();
  goal_ = goal;
  options_ = options;
  stats_ = MdpStats{};
  std::fill_n(value_.begin(), cells_, kUnreachable);
  std::fill_n(policy_.begin(), cells_, kNoMove);

  backup_in_dijkstra_order(grid);
  if (options.slip_probability > 0.0) sweep_until_converged(grid);
  extract_policy(grid);
  return hal::Status::success();
}

void MdpPlanner::backup_in_dijkstra_order(const PlanningGrid& grid) {
  heap_.clear();
  value_[index(goal_)] = 0.0;
  heap_.push_or_decrease(index(goal_), 0.0);
  while (!heap_.empty()) {
    double v = 0.0;
    const std::uint32_t k = heap_.pop(v);
    order_[stats_.reachable_cells++] = k;
    const GridCell c = grid.cell_of(k);
    // Every neighbour n whose move m leads into c gets the backup c(m) + V(c).
    for (std::size_t m = 0; m < kMoveCount; ++m) {
      const GridCell n{c.i - kMoves[m].di, c.j - kMoves[m].dj};
      if (!grid.contains(n) || !grid.move_allowed(n, m)) continue;
      const std::uint32_t nk = index(n);
      const double candidate = v + grid.move_cost(n, m);
      if (candidate < value_[nk]) {
        value_[nk] = candidate;
        heap_.push_or_decrease(nk, candidate);
      }
    }
  }
}

double MdpPlanner::action_cost(const PlanningGrid& grid, GridCell c, std::size_t m) const {
  if (!grid.move_allowed(c, m)) return kUnreachable;
  const double p = options_.slip_probability;
  if (p == 0.0)
    return grid.move_cost(c, m) + value_[index({c.i + kMoves[m].di, c.j + kMoves[m].dj})];
  // Outcomes: the intended move, or one direction to either side; blocked ones stay put.
  const std::size_t outcomes[3] = {m, (m + 1) % kMoveCount, (m + kMoveCount - 1) % kMoveCount};
  const double probability[3] = {1.0 - p, 0.5 * p, 0.5 * p};
  double expected = 0.0;
  double p_stay = 0.0;
  for (int o = 0; o < 3; ++o) {
    const std::size_t move = outcomes[o];
    if (o == 0 || grid.move_allowed(c, move)) {
      expected += probability[o] * value_[index({c.i + kMoves[move].di, c.j + kMoves[move].dj})];
    } else {
      p_stay += probability[o];
    }
  }
  // V(s) = c + p_stay V(s) + sum p V(s'), solved for V(s).
  return (grid.move_cost(c, m) + expected) / (1.0 - p_stay);
}

double MdpPlanner::backup(const PlanningGrid& grid, std::uint32_t k,
                          std::uint8_t& best_move) const {
  const GridCell c = grid.cell_of(k);
  double best = kUnreachable;
  best_move = kNoMove;
  for (std::size_t m = 0; m < kMoveCount; ++m) {
    const double q = action_cost(grid, c, m);
    if (q < best) {
      best = q;
      best_move = static_cast<std::uint8_t>(m);
    }
  }
  return best;
}

void MdpPlanner::sweep_until_converged(const PlanningGrid& grid) {
  const std::int32_t w = static_cast<std::int32_t>(grid.width());
  const std::int32_t h = static_cast<std::int32_t>(grid.height());
  const std::uint32_t goal = index(goal_);
  for (stats_.sweeps = 0; stats_.sweeps < options_.max_sweeps;) {
    // Alternate the four sweep orders, so that values travel quickly in every direction.
    const bool reverse_i = (stats_.sweeps & 1u) != 0;
    const bool reverse_j = (stats_.sweeps & 2u) != 0;
    double residual = 0.0;
    for (std::int32_t jj = 0; jj < h; ++jj) {
      const std::int32_t j = reverse_j ? h - 1 - jj : jj;
      for (std::int32_t ii = 0; ii < w; ++ii) {
        const std::int32_t i = reverse_i ? w - 1 - ii : ii;
        const std::uint32_t k = index({i, j});
        if (k == goal || value_[k] == kUnreachable) continue;  // unreachable stays unreachable
        std::uint8_t move = kNoMove;
        const double v = backup(grid, k, move);
        residual = std::max(residual, std::abs(v - value_[k]));
        value_[k] = v;
      }
    }
    ++stats_.sweeps;
    stats_.residual = residual;
    if (residual < options_.epsilon) break;
  }
}

void MdpPlanner::extract_policy(const PlanningGrid& grid) {
  double residual = 0.0;
  // order_[0] is the goal, which has no move.
  for (std::uint32_t n = 1; n < stats_.reachable_cells; ++n) {
    const std::uint32_t k = order_[n];
    const double v = backup(grid, k, policy_[k]);
    residual = std::max(residual, std::abs(v - value_[k]));
  }
  stats_.residual = residual;
  // Deterministic backups are exact up to rounding in the last place of the largest value.
  const double tolerance = std::max(options_.epsilon, 1e-12 * grid.cell_count());
  stats_.converged = residual <= tolerance;
}

}  // namespace socnav::planner
