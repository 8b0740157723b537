#include "socnav/planner/grid_regions.hpp"

namespace socnav::planner {

void GridRegions::label(const PlanningGrid& grid) {
  width_ = grid.width();
  height_ = grid.height();
  regions_ = 0;
  const std::uint32_t cells = grid.cell_count();
  for (std::uint32_t k = 0; k < cells; ++k) label_[k] = kNone;
  for (std::uint32_t seed = 0; seed < cells; ++seed) {
    if (label_[seed] != kNone || grid.occupancy(grid.cell_of(seed)) == CellOccupancy::kObstacle) {
      continue;
    }
    const std::uint32_t id = ++regions_;
    // Each cell enters the queue once (labelled as it enters), so the queue never outgrows cells.
    std::uint32_t head = 0, tail = 0;
    label_[seed] = id;
    queue_[tail++] = seed;
    while (head < tail) {
      const std::uint32_t k = queue_[head++];
      const GridCell c = grid.cell_of(k);
      const std::uint8_t moves = grid.static_moves(k);
      for (std::size_t m = 0; m < kMoveCount; ++m) {
        if ((moves & (1u << m)) == 0) continue;
        const GridCell n{c.i + kMoves[m].di, c.j + kMoves[m].dj};
        if (!grid.contains(n)) continue;
        const std::uint32_t nk = grid.index(n);
        if (label_[nk] != kNone) continue;
        label_[nk] = id;
        queue_[tail++] = nk;
      }
    }
  }
}

std::uint32_t GridRegions::region(GridCell c) const {
  if (c.i < 0 || c.j < 0 || c.i >= static_cast<std::int32_t>(width_) ||
      c.j >= static_cast<std::int32_t>(height_)) {
    return kNone;
  }
  return label_[static_cast<std::uint32_t>(c.j) * width_ + static_cast<std::uint32_t>(c.i)];
}

}  // namespace socnav::planner
