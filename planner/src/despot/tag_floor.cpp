#include "socnav/planner/despot/tag_floor.hpp"

#include <cmath>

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
  for (std::size_t d = 0; d < upper_by_distance_.size(); ++d) {
    const double g = std::pow(kDiscount, static_cast<double>(d));
    upper_by_distance_[d] = -(1.0 - g) / (1.0 - kDiscount) + 10.0 * g;
  }
  return true;
}

bool TagFloor::play(std::uint8_t& robot, std::uint8_t& opponent, int action, StepRandom& rng,
                    double& reward) const {
  if (action == kTag && robot == opponent) {
    reward = 10.0;
    return true;
  }
  reward = action == kTag ? -10.0 : -1.0;
  // The opponent moves away from where the robot is now.
  const int rx = x_of(robot), ry = y_of(robot);
  const int ox = x_of(opponent), oy = y_of(opponent);
  const double r = rng.uniform();
  if (r < 0.8) {
    int away = 0;
    if (r < 0.4) {
      const int dx = ox > rx ? 1 : ox < rx ? -1 : (rng.below(2) == 0 ? 1 : -1);
      away = dx > 0 ? kEast : kWest;
    } else {
      const int dy = oy > ry ? 1 : oy < ry ? -1 : (rng.below(2) == 0 ? 1 : -1);
      away = dy > 0 ? kNorth : kSouth;
    }
    opponent = static_cast<std::uint8_t>(move(opponent, away));
  }
  robot = static_cast<std::uint8_t>(move(robot, action));
  return false;
}

}  // namespace socnav::planner::despot
