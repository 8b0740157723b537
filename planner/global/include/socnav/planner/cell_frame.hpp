#pragma once
// A square tiling of the map's plane: cells of `cell_m` from the map's origin. The global planning
// grid is one; the social model's cells (the paper's 0.75 m) are another over the same origin, so
// that the global path can be planned on cells fine enough for real doorways while the POMDP keeps
// the cell size its rewards and step time are stated in.
#include <cmath>

#include "socnav/planner/grid_cell.hpp"

namespace socnav::planner {

struct CellFrame {
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double cell_m = 0.75;

  GridCell cell_at(double x_m, double y_m) const {
    return {static_cast<std::int32_t>(std::floor((x_m - origin_x_m) / cell_m)),
            static_cast<std::int32_t>(std::floor((y_m - origin_y_m) / cell_m))};
  }
  double centre_x_m(GridCell c) const { return origin_x_m + (c.i + 0.5) * cell_m; }
  double centre_y_m(GridCell c) const { return origin_y_m + (c.j + 0.5) * cell_m; }
};

}  // namespace socnav::planner
