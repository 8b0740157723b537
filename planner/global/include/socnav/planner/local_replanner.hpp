#pragma once
// The replan of the Avoid action, on the local window: when people (the grid's dynamic layer)
// block the path near the robot, plan a way round inside a window of cells centred on the robot,
// from the robot to the furthest cell of the old path that is inside the window and free now, and
// keep the old path from there. The window search is the MDP's Dijkstra-ordered backup restricted
// to the window, in fixed storage, and stops as soon as the robot's cell is final.
#include <array>
#include <cstdint>

#include "socnav/hal/result.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/indexed_heap.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

struct LocalReplanStats {
  std::size_t rejoin_index = 0;  // index in the old path where the new one joins it
  std::uint32_t expanded_cells = 0;
};

class LocalReplanner {
 public:
  static constexpr std::int32_t kMaxWindowSide = 32;
  static constexpr std::uint32_t kMaxWindowCells = kMaxWindowSide * kMaxWindowSide;

  // `path[robot_index]` is the robot's cell. On success `out` runs from the robot's cell round
  // the people and on along the old path to its end. kNotFound when no free path cell ahead lies
  // in the window or the window holds no way to it: the caller replans on the whole map.
  hal::Status replan(const PlanningGrid& grid, const GridPath& path, std::size_t robot_index,
                     std::int32_t window_side, GridPath& out);
  const LocalReplanStats& stats() const { return stats_; }

 private:
  std::int32_t i0_ = 0, j0_ = 0, w_ = 0, h_ = 0;  // the window, clipped to the grid
  bool in_window(GridCell c) const {
    return c.i >= i0_ && c.j >= j0_ && c.i < i0_ + w_ && c.j < j0_ + h_;
  }
  std::uint32_t local(GridCell c) const {
    return static_cast<std::uint32_t>((c.j - j0_) * w_ + (c.i - i0_));
  }

  LocalReplanStats stats_;
  std::array<double, kMaxWindowCells> value_{};
  std::array<std::uint8_t, kMaxWindowCells> next_move_{};
  IndexedHeap<kMaxWindowCells> heap_;
};

}  // namespace socnav::planner
