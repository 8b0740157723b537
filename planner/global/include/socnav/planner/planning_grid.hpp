#pragma once
// The paper's planning grid (0.75 m cells by default): each cell 0 free, 1 obstacle or 2 person,
// and for each free cell the moves a robot may make from it. A move is allowed when the target
// cell is free, a diagonal move does not cut the corner of an occupied orthogonal neighbour, and
// (for grids resampled from a map) the straight line between the two cells' waypoints is clear on
// the inflated map. People are a dynamic layer over the static grid.
//
// A cell's waypoint is where the robot passes through it. On a grid resampled from a map it is
// the point of the cell, among its pixels' centres, that keeps the most room beyond the robot's
// radius (up to kWaypointRoomM; then the one nearest the cell's centre), and the cell is free
// when the robot can stand anywhere in it. Judging a cell by its centre alone closed real
// buildings' corridors: a 1.5 m corridor that the 0.75 m cells straddle has no centre the robot
// can stand on, and 10 of 20 random routes on the Intel lab map had no way through.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/hal/result.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/planner/cell_frame.hpp"
#include "socnav/planner/grid_cell.hpp"
#include "socnav/planner/obstacle_map.hpp"

namespace socnav::planner {

enum class CellOccupancy : std::uint8_t { kFree = 0, kObstacle = 1, kPerson = 2 };

class PlanningGrid {
 public:
  static constexpr std::uint32_t kMaxSide = 1024;
  static constexpr std::uint32_t kMaxCells = kMaxSide * kMaxSide;
  static constexpr std::size_t kMaxPersonCells = 4096;

  // Resamples `map` to cells of `requested_m` (or of the map's pixels, when those are coarser)
  // over the same area. A cell is free when the robot can stand somewhere in it.
  hal::Status build(const ObstacleMap& map, double requested_m);
  // A grid given cell by cell (non-zero = obstacle), row 0 at the bottom; moves by the grid rule.
  hal::Status assign(std::uint32_t width, std::uint32_t height, double resolution_m,
                     double origin_x_m, double origin_y_m, std::span<const std::uint8_t> obstacles);

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t cell_count() const { return width_ * height_; }
  double resolution_m() const { return frame_.cell_m; }
  double origin_x_m() const { return frame_.origin_x_m; }
  double origin_y_m() const { return frame_.origin_y_m; }
  const CellFrame& frame() const { return frame_; }

  bool contains(GridCell c) const {
    return c.i >= 0 && c.j >= 0 && c.i < static_cast<std::int32_t>(width_) &&
           c.j < static_cast<std::int32_t>(height_);
  }
  std::uint32_t index(GridCell c) const {
    return static_cast<std::uint32_t>(c.j) * width_ + static_cast<std::uint32_t>(c.i);
  }
  GridCell cell_of(std::uint32_t index) const {
    return {static_cast<std::int32_t>(index % width_), static_cast<std::int32_t>(index / width_)};
  }
  CellOccupancy occupancy(GridCell c) const;
  bool free(GridCell c) const { return contains(c) && occupancy(c) == CellOccupancy::kFree; }
  // Moves out of cell `index` the static map allows (bit m for kMoves[m]); people not counted.
  std::uint8_t static_moves(std::uint32_t index) const { return moves_[index]; }
  // Whether move m from `c` is allowed now: the static map allows it and no person is in the way
  // (in the target cell or, for a diagonal, in a corner cell).
  bool move_allowed(GridCell c, std::size_t m) const;

  GridCell cell_at(double x_m, double y_m) const { return frame_.cell_at(x_m, y_m); }
  double centre_x_m(GridCell c) const { return frame_.centre_x_m(c); }
  double centre_y_m(GridCell c) const { return frame_.centre_y_m(c); }
  // Where paths pass through cell `c` (its centre on a grid given cell by cell).
  double waypoint_x_m(GridCell c) const { return centre_x_m(c) + waypoint_dx_[index(c)]; }
  double waypoint_y_m(GridCell c) const { return centre_y_m(c) + waypoint_dy_[index(c)]; }
  // Room beyond the robot's radius past which a waypoint keeps to the cell's centre.
  static constexpr double kWaypointRoomM = 0.3;
  // The cost of a move, in cells: its length, raised by up to kNearObstacleCost times where the
  // target cell's waypoint has less room than kWaypointRoomM. Paths that hug a corner by a few
  // centimetres trip the protective field (on the Willow Garage map a robot held at a corner for
  // two minutes); the extra cost keeps them in the middle of passages where there is a middle.
  // A grid given cell by cell has no such cost.
  static constexpr double kNearObstacleCost = 1.0;
  double move_cost(GridCell c, std::size_t m) const {
    const GridCell to{c.i + kMoves[m].di, c.j + kMoves[m].dj};
    return kMoves[m].cost * (1.0 + kNearObstacleCost * narrow_[index(to)] / 255.0);
  }

  // The dynamic layer: the person's cell and the cells whose centre is within radius_m of the
  // person become kPerson (free cells only). Returns false when the layer's capacity ran out (the
  // rest are not marked).
  bool mark_person(double x_m, double y_m, double radius_m);
  void clear_people();
  std::size_t person_cells() const { return person_cells_.size(); }

 private:
  hal::Status set_shape(std::uint32_t width, std::uint32_t height, double resolution_m,
                        double origin_x_m, double origin_y_m);
  // Fills moves_ by the grid rule, and by `map`'s segment check when one is given.
  void compute_moves(const ObstacleMap* map);

  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  CellFrame frame_;
  std::array<std::uint8_t, kMaxCells> obstacle_{};
  std::array<std::uint8_t, kMaxCells> person_{};
  std::array<std::uint8_t, kMaxCells> moves_{};
  std::array<std::uint8_t, kMaxCells> narrow_{};  // 255 (1 - room / kWaypointRoomM)
  std::array<float, kMaxCells> waypoint_dx_{};    // from the cell's centre
  std::array<float, kMaxCells> waypoint_dy_{};
  hal::StaticVector<std::uint32_t, kMaxPersonCells> person_cells_;
};

}  // namespace socnav::planner
