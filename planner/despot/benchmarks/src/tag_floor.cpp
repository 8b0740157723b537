#include "socnav/planner/despot/tag_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace socnav::planner::despot {
namespace {

constexpr int kDx[4] = {0, 0, 1, -1};  // N, S, E, W
constexpr int kDy[4] = {1, -1, 0, 0};
constexpr std::uint8_t kUnreached = 0xFF;

}  // namespace

bool TagFloor::build(int width, int height, std::string_view rows) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide ||
      rows.size() != static_cast<std::size_t>(width) * height) {
    return false;
  }
  width_ = width;
  height_ = height;
  cell_count_ = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      index_[y][x] = -1;
      if (rows[static_cast<std::size_t>(y) * width + x] == '#') continue;
      if (cell_count_ == kMaxCells) return false;
      index_[y][x] = static_cast<std::int16_t>(cell_count_);
      cells_[cell_count_++] = {static_cast<std::int8_t>(x), static_cast<std::int8_t>(y)};
    }
  }
  for (int c = 0; c < cell_count_; ++c) {
    for (int a = 0; a < 4; ++a) {
      const int target = cell_at(x_of(c) + kDx[a], y_of(c) + kDy[a]);
      moves_[c][a] = static_cast<std::uint8_t>(target < 0 ? c : target);
    }
  }
  // All-pairs shortest moves by breadth-first search from each cell.
  for (int from = 0; from < cell_count_; ++from) {
    std::array<std::uint8_t, kMaxCells> queue{};
    int head = 0, tail = 0;
    for (auto& d : distance_[from]) d = kUnreached;
    distance_[from][from] = 0;
    queue[tail++] = static_cast<std::uint8_t>(from);
    while (head < tail) {
      const int c = queue[head++];
      for (int a = 0; a < 4; ++a) {
        const int next = move(c, a);
        if (distance_[from][next] != kUnreached) continue;
        distance_[from][next] = static_cast<std::uint8_t>(distance_[from][c] + 1);
        queue[tail++] = static_cast<std::uint8_t>(next);
      }
    }
  }
  for (int a = 0; a < cell_count_; ++a) {
    for (int b = 0; b < cell_count_; ++b) {
      toward_[a][b] = kTag;
      for (int m = 0; m < 4 && a != b; ++m) {
        if (distance_[a][b] != kUnreached && distance_[move(a, m)][b] + 1 == distance_[a][b]) {
          toward_[a][b] = static_cast<std::int8_t>(m);
          break;
        }
      }
    }
  }
  tabulate_opponent();
  solve_seen_game();
  return true;
}

void TagFloor::tabulate_opponent() {
  for (int r = 0; r < cell_count_; ++r) {
    for (int o = 0; o < cell_count_; ++o) {
      auto& next = opponent_next_[r][o];
      next[0] = static_cast<std::uint8_t>(o);
      const auto away = [&](int mine, int theirs, int plus, int minus, int slot) {
        const int first = theirs < mine ? minus : plus;
        const int second = theirs > mine ? plus : minus;
        next[slot] = static_cast<std::uint8_t>(move(o, first));
        next[slot + 1] = static_cast<std::uint8_t>(move(o, second));
      };
      away(x_of(r), x_of(o), kEast, kWest, 1);
      away(y_of(r), y_of(o), kNorth, kSouth, 3);
    }
  }
}

// Value iteration (Gauss-Seidel) on the game with the opponent in sight: 5 actions, 5 opponent
// outcomes, |cells|^2 states; the residual shrinks by the discount each sweep, so 600 sweeps
// bound the error by 0.95^600 * 20 (far below float precision). Starting above the optimum (10 is
// the most any state is worth) keeps every iterate above it: a valid bound even if stopped early.
void TagFloor::solve_seen_game() {
  for (auto& row : seen_value_) row.fill(10.0f);
  // The value of moving (or tagging in vain) from r with the opponent at o, by the current values.
  const auto action_value = [&](int r, int o, int a) {
    const int next_robot = move(r, a);
    double expected = 0.0;
    for (int i = 0; i < kOpponentOutcomes; ++i) {
      expected += seen_value_[next_robot][opponent_after(r, o, i)] / kOpponentOutcomes;
    }
    return (a == kTag ? -10.0 : -1.0) + kDiscount * expected;
  };
  for (int sweep = 0; sweep < 600; ++sweep) {
    double residual = 0.0;
    for (int r = 0; r < cell_count_; ++r) {
      for (int o = 0; o < cell_count_; ++o) {
        double best = r == o ? 10.0 : -std::numeric_limits<double>::infinity();
        for (int a = 0; a < kActionCount; ++a) {
          if (a == kTag && r == o) continue;  // the tag, valued above
          best = std::max(best, action_value(r, o, a));
        }
        residual = std::max(residual, std::abs(best - seen_value_[r][o]));
        seen_value_[r][o] = static_cast<float>(best);
      }
    }
    if (residual < 1e-5) break;  // float precision at these values
  }
  // The greedy moves of the solved game; among equal values the shortest path's first move.
  for (int r = 0; r < cell_count_; ++r) {
    for (int o = 0; o < cell_count_; ++o) {
      int best = toward_[r][o];
      if (r != o) {
        double best_value = action_value(r, o, best);
        for (int a = 0; a < 4; ++a) {
          const double value = action_value(r, o, a);
          if (value > best_value + 1e-6) {
            best = a;
            best_value = value;
          }
        }
      }
      seen_move_[r][o] = static_cast<std::int8_t>(best);
    }
  }
}

}  // namespace socnav::planner::despot
