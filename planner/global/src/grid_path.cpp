#include "socnav/planner/grid_path.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

bool same_frame(const CellFrame& a, const CellFrame& b) {
  constexpr double kTolerance = 1e-9;
  return std::abs(a.cell_m - b.cell_m) < kTolerance &&
         std::abs(a.origin_x_m - b.origin_x_m) < kTolerance &&
         std::abs(a.origin_y_m - b.origin_y_m) < kTolerance;
}

bool neighbours_or_same(GridCell a, GridCell b) {
  return std::abs(a.i - b.i) <= 1 && std::abs(a.j - b.j) <= 1;
}

// Appends `c` unless it is the last cell. When the cell before the last is `c` or one of its
// neighbours, the last was a detour (a line crossing a cell's corner steps through a side cell):
// it is dropped, so that a diagonal line is diagonal moves, each one step of the model.
bool append_cell(GridPath& out, GridCell c) {
  std::size_t n = out.size();
  if (n > 0 && out[n - 1] == c) return true;
  if (n > 1 && neighbours_or_same(out[n - 2], c)) {
    out.pop_back();
    --n;
    if (out[n - 1] == c) return true;
  }
  return out.try_push_back(c);
}

}  // namespace

hal::Status resample_path(const PlanningGrid& grid, const GridPath& path, const CellFrame& frame,
                          GridPath& out) {
  out.clear();
  if (same_frame(grid.frame(), frame)) {
    for (const GridCell& c : path) (void)out.try_push_back(c);  // the same capacity
    return hal::Status::success();
  }
  // An eighth of a cell per sample: a line cannot cross a cell of the new frame unseen, so each
  // move is to an 8-neighbour.
  const double step_m = frame.cell_m / 8.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double x1 = grid.waypoint_x_m(path[k]), y1 = grid.waypoint_y_m(path[k]);
    const double x0 = k == 0 ? x1 : grid.waypoint_x_m(path[k - 1]);
    const double y0 = k == 0 ? y1 : grid.waypoint_y_m(path[k - 1]);
    const auto samples =
        std::max<long>(1, std::lround(std::ceil(std::hypot(x1 - x0, y1 - y0) / step_m)));
    for (long s = 1; s <= samples; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(samples);
      if (!append_cell(out, frame.cell_at(x0 + t * (x1 - x0), y0 + t * (y1 - y0)))) {
        return hal::Error::make(hal::ErrorCode::kCapacity,
                                "the path is longer than %zu cells of %.2f m", kMaxPathCells,
                                frame.cell_m);
      }
    }
  }
  return hal::Status::success();
}

}  // namespace socnav::planner
