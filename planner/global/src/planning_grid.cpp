#include "socnav/planner/planning_grid.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace socnav::planner {

hal::Status PlanningGrid::set_shape(std::uint32_t width, std::uint32_t height, double resolution_m,
                                    double origin_x_m, double origin_y_m) {
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    return hal::Error::make(hal::ErrorCode::kCapacity,
                            "planning grid of %ux%u cells: must be non-empty and at most %ux%u "
                            "(use coarser planning cells)",
                            width, height, kMaxSide, kMaxSide);
  }
  if (!(resolution_m > 0.0)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "planning resolution %g m",
                            resolution_m);
  }
  width_ = width;
  height_ = height;
  frame_ = {origin_x_m, origin_y_m, resolution_m};
  std::fill_n(person_.begin(), cell_count(), 0);
  std::fill_n(narrow_.begin(), cell_count(), 0);
  std::fill_n(waypoint_dx_.begin(), cell_count(), 0.0f);
  std::fill_n(waypoint_dy_.begin(), cell_count(), 0.0f);
  person_cells_.clear();
  return hal::Status::success();
}

hal::Status PlanningGrid::build(const ObstacleMap& map, double requested_m) {
  // Cells finer than the map's pixels would hold no pixel to judge them by.
  const double resolution_m = std::max(requested_m, map.resolution_m());
  const double width_m = map.width() * map.resolution_m();
  const double height_m = map.height() * map.resolution_m();
  const auto w = static_cast<std::uint32_t>(std::ceil(width_m / resolution_m - 1e-9));
  const auto h = static_cast<std::uint32_t>(std::ceil(height_m / resolution_m - 1e-9));
  hal::Status shaped = set_shape(w, h, resolution_m, map.origin_x_m(), map.origin_y_m());
  if (!shaped) return shaped;
  // Each cell's best pixel: the most room (capped), then the nearest to the cell's centre.
  std::vector<float> room;
  map.room_m(room);
  std::vector<float> best_room(cell_count(), -1.0f), best_offset2(cell_count(), 0.0f);
  const double r = map.resolution_m();
  for (std::uint32_t j = 0; j < map.height(); ++j) {
    for (std::uint32_t i = 0; i < map.width(); ++i) {
      const float here = room[std::size_t{j} * map.width() + i];
      if (here <= 0.0f) continue;  // blocked: the robot's centre may not be here
      const double x = map.origin_x_m() + (i + 0.5) * r, y = map.origin_y_m() + (j + 0.5) * r;
      const GridCell c = cell_at(x, y);
      if (!contains(c)) continue;
      const std::uint32_t k = index(c);
      const auto capped = static_cast<float>(std::min<double>(here, kWaypointRoomM));
      const auto dx = static_cast<float>(x - centre_x_m(c)),
                 dy = static_cast<float>(y - centre_y_m(c));
      const float offset2 = dx * dx + dy * dy;
      if (capped > best_room[k] || (capped == best_room[k] && offset2 < best_offset2[k])) {
        best_room[k] = capped;
        best_offset2[k] = offset2;
        waypoint_dx_[k] = dx;
        waypoint_dy_[k] = dy;
      }
    }
  }
  for (std::uint32_t k = 0; k < cell_count(); ++k) {
    obstacle_[k] = best_room[k] < 0.0f ? 1 : 0;
    if (best_room[k] >= 0.0f) {
      narrow_[k] =
          static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - best_room[k] / kWaypointRoomM)));
    }
  }
  compute_moves(&map);
  return hal::Status::success();
}

hal::Status PlanningGrid::assign(std::uint32_t width, std::uint32_t height, double resolution_m,
                                 double origin_x_m, double origin_y_m,
                                 std::span<const std::uint8_t> obstacles) {
  if (obstacles.size() != std::size_t{width} * height) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "planning grid: %zu cells given for %ux%u", obstacles.size(), width,
                            height);
  }
  hal::Status shaped = set_shape(width, height, resolution_m, origin_x_m, origin_y_m);
  if (!shaped) return shaped;
  for (std::uint32_t k = 0; k < cell_count(); ++k) obstacle_[k] = obstacles[k] != 0 ? 1 : 0;
  compute_moves(nullptr);
  return hal::Status::success();
}

void PlanningGrid::compute_moves(const ObstacleMap* map) {
  const auto blocked = [this](GridCell c) { return !contains(c) || obstacle_[index(c)] != 0; };
  for (std::uint32_t k = 0; k < cell_count(); ++k) {
    moves_[k] = 0;
    const GridCell c = cell_of(k);
    if (obstacle_[k] != 0) continue;
    for (std::size_t m = 0; m < kMoveCount; ++m) {
      const GridCell n{c.i + kMoves[m].di, c.j + kMoves[m].dj};
      if (blocked(n)) continue;
      // No corner cutting: both cells beside a diagonal move must be free.
      if (is_diagonal(m) && (blocked({n.i, c.j}) || blocked({c.i, n.j}))) continue;
      if (map != nullptr &&
          !map->segment_clear(waypoint_x_m(c), waypoint_y_m(c), waypoint_x_m(n), waypoint_y_m(n))) {
        continue;
      }
      moves_[k] |= static_cast<std::uint8_t>(1u << m);
    }
  }
}

CellOccupancy PlanningGrid::occupancy(GridCell c) const {
  const std::uint32_t k = index(c);
  if (obstacle_[k] != 0) return CellOccupancy::kObstacle;
  return person_[k] != 0 ? CellOccupancy::kPerson : CellOccupancy::kFree;
}

bool PlanningGrid::move_allowed(GridCell c, std::size_t m) const {
  if ((moves_[index(c)] & (1u << m)) == 0) return false;
  const GridCell n{c.i + kMoves[m].di, c.j + kMoves[m].dj};
  if (person_[index(n)] != 0) return false;
  return !is_diagonal(m) || (person_[index({n.i, c.j})] == 0 && person_[index({c.i, n.j})] == 0);
}

bool PlanningGrid::mark_person(double x_m, double y_m, double radius_m) {
  const GridCell lo = cell_at(x_m - radius_m, y_m - radius_m);
  const GridCell hi = cell_at(x_m + radius_m, y_m + radius_m);
  for (std::int32_t j = std::max(lo.j, 0);
       j <= std::min(hi.j, static_cast<std::int32_t>(height_) - 1); ++j) {
    for (std::int32_t i = std::max(lo.i, 0);
         i <= std::min(hi.i, static_cast<std::int32_t>(width_) - 1); ++i) {
      const GridCell c{i, j};
      const std::uint32_t k = index(c);
      if (obstacle_[k] != 0 || person_[k] != 0) continue;
      // The person's own cell, and every cell whose centre is within the radius.
      const bool own_cell = c == cell_at(x_m, y_m);
      if (!own_cell && std::hypot(centre_x_m(c) - x_m, centre_y_m(c) - y_m) > radius_m) continue;
      if (!person_cells_.try_push_back(k)) return false;
      person_[k] = 1;
    }
  }
  return true;
}

void PlanningGrid::clear_people() {
  for (std::uint32_t k : person_cells_) person_[k] = 0;
  person_cells_.clear();
}

}  // namespace socnav::planner
