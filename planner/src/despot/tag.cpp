#include "socnav/planner/despot/tag.hpp"

#include <cmath>

namespace socnav::planner::despot {
namespace {

constexpr int kDx[4] = {0, 0, 1, -1};  // N, S, E, W
constexpr int kDy[4] = {1, -1, 0, 0};

}  // namespace

Tag::Tag() {
  // Rows 0 and 1 span x = 0..9; rows 2 to 4 only x = 5..7: 20 + 9 = 29 cells.
  int n = 0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 10; ++x) {
      if (y < 2 || (x >= 5 && x <= 7)) cells_[n++] = {static_cast<std::int8_t>(x), static_cast<std::int8_t>(y)};
    }
  }
  for (int c = 0; c < kCells; ++c) {
    for (int a = 0; a < 4; ++a) {
      const int target = cell_at(cells_[c][0] + kDx[a], cells_[c][1] + kDy[a]);
      moves_[c][a] = static_cast<std::uint8_t>(target < 0 ? c : target);
    }
  }
  // The robot needs at least d moves (the opponent never comes closer), then the tag.
  for (std::size_t d = 0; d < upper_by_distance_.size(); ++d) {
    const double g = std::pow(discount(), static_cast<double>(d));
    upper_by_distance_[d] = -(1.0 - g) / (1.0 - discount()) + 10.0 * g;
  }
  // All-pairs shortest moves by breadth-first search from each cell (init only).
  for (int from = 0; from < kCells; ++from) {
    std::array<int, kCells> queue{};
    int head = 0, tail = 0;
    for (auto& d : distance_[from]) d = 0xFF;
    distance_[from][from] = 0;
    queue[tail++] = from;
    while (head < tail) {
      const int c = queue[head++];
      for (int a = 0; a < 4; ++a) {
        const int next = move(c, a);
        if (distance_[from][next] != 0xFF) continue;
        distance_[from][next] = static_cast<std::uint8_t>(distance_[from][c] + 1);
        queue[tail++] = next;
      }
    }
  }
  for (int a = 0; a < kCells; ++a) {
    for (int b = 0; b < kCells; ++b) {
      toward_[a][b] = kTag;
      for (int m = 0; m < 4 && a != b; ++m) {
        if (distance_[move(a, m)][b] + 1 == distance_[a][b]) {
          toward_[a][b] = static_cast<std::int8_t>(m);
          break;
        }
      }
    }
  }
}

int Tag::cell_at(int x, int y) const {
  for (int c = 0; c < kCells; ++c) {
    if (cells_[c][0] == x && cells_[c][1] == y) return c;
  }
  return -1;
}

Observation Tag::observe(const State& s) {
  return static_cast<Observation>(s.robot) * 2 + (s.robot == s.opponent ? 1 : 0);
}

bool Tag::step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const {
  if (action == kTag && s.robot == s.opponent) {
    reward = 10.0;
    obs = observe(s);
    return true;
  }
  reward = action == kTag ? -10.0 : -1.0;
  // The opponent moves away from where the robot is now.
  const int rx = x_of(s.robot), ry = y_of(s.robot);
  const int ox = x_of(s.opponent), oy = y_of(s.opponent);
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
    s.opponent = static_cast<std::uint8_t>(move(s.opponent, away));
  }
  if (action != kTag) s.robot = static_cast<std::uint8_t>(move(s.robot, action));
  obs = observe(s);
  return false;
}

double Tag::observation_probability(const State& s, int, Observation obs) const {
  return observe(s) == obs ? 1.0 : 0.0;
}

Tag::State Tag::sample_initial(StepRandom& rng) const {
  return State{static_cast<std::uint8_t>(rng.below(kCells)),
               static_cast<std::uint8_t>(rng.below(kCells))};
}

Tag::State Tag::initial_belief_particle(const State& truth, StepRandom& rng) const {
  return State{truth.robot, static_cast<std::uint8_t>(rng.below(kCells))};
}

double Tag::upper_bound(const State& s) const {
  return upper_by_distance_[distance_[s.robot][s.opponent]];
}

int Tag::default_action(std::span<const Particle<State>> particles) const {
  // Head for the opponent's most likely cell; tag when there. All particles of a node share the
  // robot's cell (it is observed), so the action depends on the node's belief only.
  // The histogram is taken over at most 64 evenly spaced particles: the rollouts call this every
  // step, and a policy that looks at a fixed subsample is as valid as one that looks at all.
  if (particles.empty()) return kTag;
  std::array<double, kCells> mass{};
  const std::size_t stride = (particles.size() + 63) / 64;
  for (std::size_t i = 0; i < particles.size(); i += stride) {
    mass[particles[i].state.opponent] += particles[i].weight;
  }
  int mode = 0;
  for (int c = 1; c < kCells; ++c) {
    if (mass[c] > mass[mode]) mode = c;
  }
  return toward_[particles[0].state.robot][mode];
}

}  // namespace socnav::planner::despot
