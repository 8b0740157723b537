#pragma once
// Grids for the planner tests: drawn ones and seeded random ones.
#include <cstdint>
#include <string_view>
#include <vector>

#include "socnav/hal/random.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner::testing {

// Cells from rows of '#' and '.', the first row at the top.
inline std::vector<std::uint8_t> cells_from_rows(std::initializer_list<std::string_view> rows,
                                                 std::uint32_t& width, std::uint32_t& height) {
  height = static_cast<std::uint32_t>(rows.size());
  width = static_cast<std::uint32_t>(rows.begin()->size());
  std::vector<std::uint8_t> cells(std::size_t{width} * height);
  std::uint32_t r = 0;
  for (std::string_view row : rows) {
    for (std::uint32_t i = 0; i < width; ++i) {
      cells[std::size_t{height - 1 - r} * width + i] = row[i] == '#' ? 1 : 0;
    }
    ++r;
  }
  return cells;
}

inline void assign_rows(PlanningGrid& grid, std::initializer_list<std::string_view> rows) {
  std::uint32_t w = 0, h = 0;
  const auto cells = cells_from_rows(rows, w, h);
  (void)grid.assign(w, h, 1.0, 0.0, 0.0, cells);
}

// A width x height grid with `fraction` of the cells occupied at random.
inline std::vector<std::uint8_t> random_cells(std::uint32_t width, std::uint32_t height,
                                              double fraction, std::uint64_t seed) {
  hal::Random rng(seed);
  std::vector<std::uint8_t> cells(std::size_t{width} * height);
  for (auto& c : cells) c = rng.bernoulli(fraction) ? 1 : 0;
  return cells;
}

}  // namespace socnav::planner::testing
