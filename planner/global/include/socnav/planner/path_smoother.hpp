#pragma once
// Turns the grid path into the path the robot follows (the paper: "a smooth path with cubic
// spline interpolation"): a clamped cubic spline through the cell centres in chord-length
// parameter, sampled at a fixed step and checked against the inflated map. Where a spline bulges
// into an obstacle, knots are added at the mid-points of the nearby grid segments so the curve
// hugs the grid path more tightly; if that still fails, the straight grid path is used, which the
// grid's move check has already proved free.
#include <array>
#include <cstddef>

#include "socnav/hal/result.hpp"
#include "socnav/planner/cubic_spline.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

struct SmoothingOptions {
  double step_m = 0.05;  // distance between samples
  std::uint32_t max_densify_rounds = 6;
};

// The true start and goal points (the robot is rarely at its cell's centre, and the goal is a
// point, not a cell). Each replaces the centre of its end cell when the straight line from it to
// the next cell's centre is clear.
struct PathEnds {
  double start_x_m, start_y_m;
  double goal_x_m, goal_y_m;
};

class PathSmoother {
 public:
  static constexpr std::size_t kMaxKnots = 2 * kMaxPathCells;

  hal::Status smooth(const PlanningGrid& grid, const ObstacleMap& map, const GridPath& path,
                     const SmoothingOptions& options, SmoothPath& out,
                     const PathEnds* ends = nullptr);

 private:
  // Fits and samples the spline through knots_; returns the index of the first knot interval
  // whose samples are blocked, or kClear.
  static constexpr std::size_t kClear = static_cast<std::size_t>(-1);
  std::size_t sample_spline(const ObstacleMap& map, double step_m, SmoothPath& out);
  void sample_polyline(double step_m, SmoothPath& out);

  std::size_t knot_count_ = 0;
  std::array<double, kMaxKnots> knot_x_{};
  std::array<double, kMaxKnots> knot_y_{};
  std::array<double, kMaxKnots> knot_t_{};
  std::array<double, kMaxKnots> scratch_x_{};
  std::array<double, kMaxKnots> scratch_y_{};
  ClampedCubicSpline<kMaxKnots> spline_x_;
  ClampedCubicSpline<kMaxKnots> spline_y_;
};

}  // namespace socnav::planner
