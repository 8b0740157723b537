#pragma once
// Which free cells of the planning grid can reach which: the grid's connected regions under its
// static moves (people not counted). Labelled once when a map is set (initialisation); a goal is
// then known reachable or not in constant time, before the planner is asked for it. Moves are
// symmetric (a free target, no cut corner, a clear line both ways), so regions are well defined.
#include <array>
#include <cstdint>

#include "socnav/planner/grid_cell.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

class GridRegions {
 public:
  static constexpr std::uint32_t kNone = 0;  // an obstacle cell, or outside the grid

  // Labels every free cell of `grid` by a breadth-first walk over its static moves.
  void label(const PlanningGrid& grid);
  std::uint32_t region(GridCell c) const;
  std::uint32_t regions() const { return regions_; }

 private:
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::uint32_t regions_ = 0;
  std::array<std::uint32_t, PlanningGrid::kMaxCells> label_{};
  std::array<std::uint32_t, PlanningGrid::kMaxCells> queue_{};
};

}  // namespace socnav::planner
