#pragma once
// Paths: the cells the policy visits from the robot to the goal, and the smoothed path the
// controller follows. Both have fixed capacities; a path that does not fit is an error.
#include <cstddef>
#include <cstdint>

#include "socnav/hal/result.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/planner/cell_frame.hpp"
#include "socnav/planner/grid_cell.hpp"

namespace socnav::planner {

class MdpPlanner;
class PlanningGrid;

inline constexpr std::size_t kMaxPathCells = 8192;
using GridPath = hal::StaticVector<GridCell, kMaxPathCells>;

struct PathPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double s_m = 0.0;  // distance along the path from its start
};

enum class Smoothing : std::uint8_t {
  kSpline,           // the clamped cubic spline through the cell centres
  kDensifiedSpline,  // the same with extra knots where the first one left the free space
  kPolyline,         // straight segments between cell centres (always collision-free)
};
const char* to_string(Smoothing smoothing);

inline constexpr std::size_t kMaxPathPoints = 32768;

struct SmoothPath {
  hal::StaticVector<PathPoint, kMaxPathPoints> points;
  Smoothing smoothing = Smoothing::kPolyline;
  double length_m = 0.0;
};

// Follows the policy from `start` to the goal. Errors: start outside the grid, in an obstacle,
// with no way to the goal, or a path longer than the capacity.
hal::Status extract_path(const MdpPlanner& mdp, const PlanningGrid& grid, GridCell start,
                         GridPath& out);

// The grid path in the cells of another frame over the same map (the social model's): the cells
// that the line through the path's waypoints crosses, in order, each move to an 8-neighbour,
// leaving out any cell whose neighbours on the path are neighbours themselves (a corner crossed,
// or a cell entered and straight left): a diagonal line is diagonal moves. A frame equal to the
// grid's gets the path itself. Errors: a path longer than the capacity in the new cells.
hal::Status resample_path(const PlanningGrid& grid, const GridPath& path, const CellFrame& frame,
                          GridPath& out);

}  // namespace socnav::planner
