#include "socnav/planner/grid_path.hpp"

#include "socnav/planner/mdp_planner.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

const char* to_string(Smoothing smoothing) {
  switch (smoothing) {
    case Smoothing::kSpline:
      return "spline";
    case Smoothing::kDensifiedSpline:
      return "densified-spline";
    case Smoothing::kPolyline:
      return "polyline";
  }
  return "?";
}

hal::Status extract_path(const MdpPlanner& mdp, const PlanningGrid& grid, GridCell start,
                         GridPath& out) {
  out.clear();
  if (!grid.contains(start)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the start cell (%d, %d) is outside the %ux%u planning grid", start.i,
                            start.j, grid.width(), grid.height());
  }
  if (grid.occupancy(start) == CellOccupancy::kObstacle) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the start cell (%d, %d) is an obstacle (or too close to one for the "
                            "robot)",
                            start.i, start.j);
  }
  if (!mdp.reachable(start)) {
    return hal::Error::make(hal::ErrorCode::kNotFound,
                            "no way from cell (%d, %d) to the goal cell (%d, %d)", start.i, start.j,
                            mdp.goal().i, mdp.goal().j);
  }
  GridCell c = start;
  // Each step moves to a cell of lower value, so the walk ends at the goal; the capacity bounds it.
  while (true) {
    if (!out.try_push_back(c)) {
      return hal::Error::make(hal::ErrorCode::kCapacity,
                              "the path from (%d, %d) is longer than %zu cells", start.i, start.j,
                              kMaxPathCells);
    }
    if (c == mdp.goal()) return hal::Status::success();
    const std::uint8_t m = mdp.action(c);
    if (m == kNoMove) {
      return hal::Error::make(hal::ErrorCode::kNotFound, "the policy has no move at (%d, %d)", c.i,
                              c.j);
    }
    c = GridCell{c.i + kMoves[m].di, c.j + kMoves[m].dj};
  }
}

}  // namespace socnav::planner
