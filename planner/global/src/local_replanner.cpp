#include "socnav/planner/local_replanner.hpp"

#include <algorithm>
#include <limits>

namespace socnav::planner {

hal::Status LocalReplanner::replan(const PlanningGrid& grid, const GridPath& path,
                                   std::size_t robot_index, std::int32_t window_side,
                                   GridPath& out) {
  out.clear();
  stats_ = LocalReplanStats{};
  if (robot_index >= path.size() || window_side < 3 || window_side > kMaxWindowSide) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "local replan: robot index %zu of %zu, window %d (3 to %d)",
                            robot_index, path.size(), window_side, kMaxWindowSide);
  }
  const GridCell robot = path[robot_index];
  i0_ = std::max(0, robot.i - window_side / 2);
  j0_ = std::max(0, robot.j - window_side / 2);
  w_ = std::min(static_cast<std::int32_t>(grid.width()) - i0_, window_side);
  h_ = std::min(static_cast<std::int32_t>(grid.height()) - j0_, window_side);

  // Rejoin where the old path last is free before it first leaves the window.
  std::size_t rejoin = robot_index;
  for (std::size_t k = robot_index + 1; k < path.size() && in_window(path[k]); ++k) {
    if (grid.occupancy(path[k]) == CellOccupancy::kFree) rejoin = k;
  }
  if (rejoin == robot_index) {
    return hal::Error::make(hal::ErrorCode::kNotFound,
                            "local replan: no free cell of the path ahead in the window");
  }
  stats_.rejoin_index = rejoin;

  // Backups in Dijkstra order from the rejoin cell, inside the window, until the robot is final.
  const GridCell target = path[rejoin];
  const std::uint32_t cells = static_cast<std::uint32_t>(w_ * h_);
  std::fill_n(value_.begin(), cells, std::numeric_limits<double>::infinity());
  std::fill_n(next_move_.begin(), cells, kNoMove);
  heap_.clear();  // an earlier search may have stopped with cells still queued
  value_[local(target)] = 0.0;
  heap_.push_or_decrease(local(target), 0.0);
  bool reached = false;
  while (!heap_.empty()) {
    double v = 0.0;
    const std::uint32_t k = heap_.pop(v);
    ++stats_.expanded_cells;
    const GridCell c{i0_ + static_cast<std::int32_t>(k % static_cast<std::uint32_t>(w_)),
                     j0_ + static_cast<std::int32_t>(k / static_cast<std::uint32_t>(w_))};
    if (c == robot) {
      reached = true;
      break;
    }
    for (std::size_t m = 0; m < kMoveCount; ++m) {
      const GridCell n{c.i - kMoves[m].di, c.j - kMoves[m].dj};
      if (!in_window(n) || !grid.move_allowed(n, m)) continue;
      const std::uint32_t nk = local(n);
      const double candidate = v + grid.move_cost(n, m);
      if (candidate < value_[nk]) {
        value_[nk] = candidate;
        next_move_[nk] = static_cast<std::uint8_t>(m);
        heap_.push_or_decrease(nk, candidate);
      }
    }
  }
  if (!reached) {
    return hal::Error::make(hal::ErrorCode::kNotFound,
                            "local replan: no way round inside the %dx%d window", w_, h_);
  }
  // Robot to the rejoin cell by the window's policy, then the old path.
  for (GridCell c = robot;;
       c = {c.i + kMoves[next_move_[local(c)]].di, c.j + kMoves[next_move_[local(c)]].dj}) {
    if (!out.try_push_back(c)) break;
    if (c == target) break;
  }
  for (std::size_t k = rejoin + 1; k < path.size(); ++k) {
    if (!out.try_push_back(path[k])) {
      return hal::Error::make(hal::ErrorCode::kCapacity,
                              "local replan: the new path is longer "
                              "than %zu cells",
                              kMaxPathCells);
    }
  }
  return hal::Status::success();
}

}  // namespace socnav::planner
