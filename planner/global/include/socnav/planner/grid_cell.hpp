#pragma once
// Cells of the planning grid and the paper's eight moves {E, EN, N, NW, W, WS, S, SE}.
#include <array>
#include <cstdint>
#include <numbers>

namespace socnav::planner {

struct GridCell {
  std::int32_t i = 0;  // column, +x
  std::int32_t j = 0;  // row, +y
  bool operator==(const GridCell&) const = default;
};

struct Move {
  std::int8_t di;
  std::int8_t dj;
  double cost;  // in cells: 1 straight, sqrt 2 diagonal
  const char* name;
};

inline constexpr std::size_t kMoveCount = 8;
inline constexpr std::uint8_t kNoMove = 0xFF;  // the goal, an obstacle, or no way to the goal
// In the paper's order, counter-clockwise from east.
inline constexpr std::array<Move, kMoveCount> kMoves = {{
    {1, 0, 1.0, "E"},
    {1, 1, std::numbers::sqrt2, "EN"},
    {0, 1, 1.0, "N"},
    {-1, 1, std::numbers::sqrt2, "NW"},
    {-1, 0, 1.0, "W"},
    {-1, -1, std::numbers::sqrt2, "WS"},
    {0, -1, 1.0, "S"},
    {1, -1, std::numbers::sqrt2, "SE"},
}};

constexpr bool is_diagonal(std::size_t move) {
  return (move & 1u) != 0;
}
// The move that undoes `move`.
constexpr std::size_t opposite(std::size_t move) {
  return (move + 4) % kMoveCount;
}

}  // namespace socnav::planner
