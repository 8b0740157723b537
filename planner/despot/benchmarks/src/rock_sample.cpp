#include "socnav/planner/despot/rock_sample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace socnav::planner::despot {
namespace {

constexpr double kHalfEfficiencyDistance = 20.0;
constexpr std::int8_t kLayout78[8][2] = {{2, 0}, {0, 1}, {3, 1}, {6, 3},
                                         {2, 4}, {3, 4}, {5, 5}, {1, 6}};
constexpr std::int8_t kLayout1111[11][2] = {{0, 3}, {0, 7}, {1, 8}, {2, 4}, {3, 3}, {3, 8},
                                            {4, 3}, {5, 8}, {6, 1}, {9, 3}, {9, 9}};
// RS(15,15) has no published layout: the DESPOT authors' released code draws it at start-up,
// each rock a cell (x, y) from C's rand_r seeded 0, "% 15", redrawn when taken. Built with GCC,
// which evaluates the two draws of Coord(x, y) right to left, y is drawn first; these are the
// cells that gives.
constexpr std::int8_t kLayout1515[15][2] = {{14, 14}, {14, 2}, {3, 3},  {8, 14}, {3, 5},
                                            {12, 7},  {1, 11}, {12, 6}, {11, 7}, {12, 9},
                                            {11, 4},  {2, 6},  {13, 8}, {5, 4},  {7, 13}};

int manhattan(int x0, int y0, int x1, int y1) {
  return std::abs(x0 - x1) + std::abs(y0 - y1);
}

// The sensor's accuracy at an offset (dx, dy) from the rock: (1 + 2^(-d / d0)) / 2.
double accuracy_at(int dx, int dy) {
  return 0.5 * (1.0 + std::pow(2.0, -std::hypot(dx, dy) / kHalfEfficiencyDistance));
}

}  // namespace

hal::Result<RockSample> RockSample::make(int size, int rocks) {
  RockSample m;
  m.size_ = size;
  m.rocks_ = rocks;
  const std::int8_t(*layout)[2] = nullptr;
  if (size == 7 && rocks == 8) {
    layout = kLayout78;
  } else if (size == 11 && rocks == 11) {
    layout = kLayout1111;
  } else if (size == 15 && rocks == 15) {
    layout = kLayout1515;
  } else {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "RockSample(%d, %d): only (7,8), (11,11) and (15,15) are defined", size,
                            rocks);
  }
  m.start_x_ = 0;
  m.start_y_ = size / 2;
  m.rock_at_.fill(-1);
  for (int i = 0; i < rocks; ++i) {
    m.rock_[i] = {layout[i][0], layout[i][1]};
    m.rock_at_[static_cast<std::size_t>(layout[i][1] * kMaxSide + layout[i][0])] =
        static_cast<std::int8_t>(i);
  }
  // The sensor's accuracy by the rover's offset from a rock: a check is mostly this, and pow is
  // dear.
  for (int dx = 0; dx < kMaxSide; ++dx) {
    for (int dy = 0; dy < kMaxSide; ++dy) {
      m.accuracy_[static_cast<std::size_t>(dx)][static_cast<std::size_t>(dy)] = accuracy_at(dx, dy);
    }
  }
  double g = 1.0;
  for (double& d : m.discount_pow_) {
    d = g;
    g *= m.discount();
  }
  m.solve_known_rocks();
  return m;
}

void RockSample::solve_known_rocks() {
  // V(cell, S) = max( exit: 10 gamma^(size - 1 - x),
  //                   max over r in S: gamma^d(cell, r) (10 + gamma V(r, S - r)) )
  // over subsets in increasing order, since S - r < S. Checking is worthless when the rocks are
  // known, and moves are deterministic, so this is the MDP's optimum. The rock each maximum
  // chose (or the exit) is kept too: it is the optimal tour the default policy follows.
  const std::size_t cells = static_cast<std::size_t>(size_) * size_;
  const std::size_t sets = std::size_t{1} << rocks_;
  auto value = std::make_shared<std::vector<float>>(cells * sets);
  auto next = std::make_shared<std::vector<std::int8_t>>(cells * sets);
  std::vector<int> rock_cell(static_cast<std::size_t>(rocks_));
  for (int r = 0; r < rocks_; ++r) rock_cell[r] = rock_[r][1] * size_ + rock_[r][0];
  for (std::size_t set = 0; set < sets; ++set) {
    for (std::size_t cell = 0; cell < cells; ++cell) {
      const int x = static_cast<int>(cell) % size_, y = static_cast<int>(cell) / size_;
      double best = 10.0 * discount_pow_[size_ - 1 - x];
      std::int8_t choice = kExitNext;
      for (int r = 0; r < rocks_; ++r) {
        if (((set >> r) & 1u) == 0) continue;
        const int d = manhattan(x, y, rock_[r][0], rock_[r][1]);
        const double after = (*value)[(set & ~(std::size_t{1} << r)) * cells + rock_cell[r]];
        const double via = discount_pow_[d] * (10.0 + discount() * after);
        if (via > best) {
          best = via;
          choice = static_cast<std::int8_t>(r);
        }
      }
      (*value)[set * cells + cell] = static_cast<float>(best);
      (*next)[set * cells + cell] = choice;
    }
  }
  known_rocks_value_ = std::move(value);
  known_rocks_next_ = std::move(next);
}

double RockSample::accuracy_off_grid(int dx, int dy) {
  return accuracy_at(dx, dy);
}

double RockSample::observation_probability(const State& s, int action, Observation obs) const {
  if (action < kFirstCheck) return obs == kNone ? 1.0 : 0.0;
  const int rock = action - kFirstCheck;
  const bool good = (s.good >> rock) & 1u;
  const double accuracy = check_accuracy(s, rock);
  if (obs == kNone) return 0.0;
  return (obs == kGood) == good ? accuracy : 1.0 - accuracy;
}

RockSample::State RockSample::sample_initial(StepRandom& rng) const {
  State s{static_cast<std::int8_t>(start_x_), static_cast<std::int8_t>(start_y_), 0};
  for (int i = 0; i < rocks_; ++i) {
    if (rng.below(2) == 1) s.good = static_cast<std::uint16_t>(s.good | (1u << i));
  }
  return s;
}

RockSample::State RockSample::initial_belief_particle(const State& truth, StepRandom& rng) const {
  State s = sample_initial(rng);
  s.x = truth.x;
  s.y = truth.y;
  return s;
}

double RockSample::upper_bound(const State& s) const {
  // Rounded up a little: the table is single precision.
  const std::size_t cells = static_cast<std::size_t>(size_) * size_;
  return 1e-4 + (*known_rocks_value_)[std::size_t{s.good} * cells +
                                      static_cast<std::size_t>(s.y * size_ + s.x)];
}

namespace {

// Byte b spread over a 64-bit word, bit i of b in the low bit of byte i: adding these counts
// eight rocks' good particles at once.
constexpr std::array<std::uint64_t, 256> kSpreadBits = [] {
  std::array<std::uint64_t, 256> table{};
  for (std::size_t b = 0; b < 256; ++b) {
    for (int i = 0; i < 8; ++i) {
      if ((b >> i) & 1u) table[b] |= std::uint64_t{1} << (8 * i);
    }
  }
  return table;
}();

}  // namespace

void RockSample::expected_sample_rewards(std::span<const Particle<State>> particles,
                                         std::array<double, kMaxRocks>& expected,
                                         double& weight) const {
  const double w = particles[0].weight;
  const bool equal_weights = std::all_of(particles.begin(), particles.end(),
                                         [w](const Particle<State>& p) { return p.weight == w; });
  if (!equal_weights) {
    weight = 0.0;
    expected = {};
    for (const auto& p : particles) {
      weight += p.weight;
      for (int i = 0; i < rocks_; ++i)
        expected[i] += p.weight * (((p.state.good >> i) & 1u) ? 10.0 : -10.0);
    }
    return;
  }
  // The tree's particles all weigh 1/K: count the good ones per rock, a byte per rock in two
  // words (rocks 0-7, 8-15), emptied into the totals before a byte could overflow.
  std::array<std::uint32_t, kMaxRocks> good{};  // two words of eight bytes: kMaxRocks is 16
  std::uint64_t low = 0, high = 0;
  auto empty_bytes = [&] {
    for (int i = 0; i < 8; ++i) {
      good[i] += static_cast<std::uint32_t>((low >> (8 * i)) & 0xffu);
      good[8 + i] += static_cast<std::uint32_t>((high >> (8 * i)) & 0xffu);
    }
    low = high = 0;
  };
  int in_bytes = 0;
  for (const auto& p : particles) {
    low += kSpreadBits[p.state.good & 0xffu];
    high += kSpreadBits[p.state.good >> 8];
    if (++in_bytes == 255) {
      empty_bytes();
      in_bytes = 0;
    }
  }
  empty_bytes();
  const auto n = static_cast<double>(particles.size());
  weight = w * n;
  for (int i = 0; i < rocks_; ++i) expected[i] = 10.0 * w * (2.0 * good[i] - n);
}

// The first move from (x, y) toward the rock: east or west, then north or south; `there` once on
// it.
int RockSample::move_toward(int x, int y, int rock, int there) const {
  const int rx = rock_[rock][0], ry = rock_[rock][1];
  return rx > x ? kEast : rx < x ? kWest : ry > y ? kNorth : ry < y ? kSouth : there;
}

// Where a tour of the rocks leads: its first action and its value, exact for the node's
// scenarios. `next_rock(x, y, left)` picks the rock the tour goes to from (x, y) while `left` is
// left, or kExitNext to leave east.
// Blind (learn false), it samples each rock on arrival, earning the rock's expected reward, and
// leaves after the last one. Learning, it first checks each rock the scenarios disagree about,
// standing on it, where a check is exact (accuracy (1 + 2^0) / 2 = 1); it then samples where it
// was good and checks once more where it was bad. That is two steps a rock whatever it was, so
// every scenario keeps the same clock and the value is exact from the rocks' good weights alone.
// A rock all scenarios hold good is sampled at once. A learning tour leaves after whichever of its
// rocks gives the most (or at once).
template <typename NextRock>
ValuedAction RockSample::tour(int x, int y, std::size_t left,
                              const std::array<double, kMaxRocks>& expected, double weight,
                              bool learn, NextRock&& next_rock) const {
  // Leave: size - x moves east, the last of which exits with +10.
  auto exit_value = [&](int from_x, double d) {
    return d * discount_pow_[size_ - 1 - from_x] * 10.0 * weight;
  };
  ValuedAction best{kEast, learn ? exit_value(x, 1.0) : -std::numeric_limits<double>::infinity()};
  int first_action = -1;
  double value = 0.0;
  double discount = 1.0;
  // Each visit takes a rock out of `left`: at most `rocks_` of them.
  for (int visits = 0; visits < rocks_; ++visits) {
    const int rock = next_rock(x, y, left);
    if (rock == kExitNext) break;
    const int rx = rock_[rock][0], ry = rock_[rock][1];
    const double good_weight = 0.5 * (expected[rock] / 10.0 + weight);  // +10 good, -10 bad
    const bool sure = !learn || good_weight >= weight * (1.0 - 1e-9);
    if (first_action < 0)
      first_action = move_toward(x, y, rock, sure ? kSample : kFirstCheck + rock);
    discount *= discount_pow_[manhattan(x, y, rx, ry)];                 // the moves
    if (!sure) discount *= discount_pow_[1];                            // the check
    value += discount * (learn ? 10.0 * good_weight : expected[rock]);  // the sample
    discount *= discount_pow_[1];
    left &= ~(std::size_t{1} << rock);
    x = rx;
    y = ry;
    if (learn && value + exit_value(x, discount) > best.value)
      best = {first_action, value + exit_value(x, discount)};
  }
  if (value + exit_value(x, discount) > best.value) {
    best = {first_action < 0 ? kEast : first_action, value + exit_value(x, discount)};
  }
  return best;
}

ValuedAction RockSample::analytic_default(std::span<const Particle<State>> particles) const {
  // The best of four policies. Two open-loop ones over the rocks worth sampling in expectation
  // under the node's particles: the nearest such rock each time (the DESPOT authors' ENT), and
  // the known-rocks MDP's optimal tour for that set (their mode-MDP, MMAP); each sample earns the
  // rock's expected reward, whatever the tour assumed. And the same two orders as learning tours
  // (above) over every rock some scenario holds good: with the rocks unknown these are the ones
  // that earn. All particles share the rover's cell.
  if (particles.empty()) return {kEast, 0.0};
  double weight = 0.0;
  std::array<double, kMaxRocks> expected{};
  expected_sample_rewards(particles, expected, weight);
  std::size_t worth = 0;
  for (int i = 0; i < rocks_; ++i) {
    if (expected[i] > 0.0) worth |= std::size_t{1} << i;
  }
  const int x = particles[0].state.x, y = particles[0].state.y;
  auto nearest_rock = [&](int cx, int cy, std::size_t left) {
    int best = kExitNext, best_d = 1 << 20;
    for (int i = 0; i < rocks_; ++i) {
      const int d = manhattan(cx, cy, rock_[i][0], rock_[i][1]);
      if (((left >> i) & 1u) != 0 && d < best_d) {
        best = i;
        best_d = d;
      }
    }
    return best;
  };
  const std::size_t cells = static_cast<std::size_t>(size_) * size_;
  auto optimal_next = [&](int cx, int cy, std::size_t left) {
    return int{(*known_rocks_next_)[left * cells + static_cast<std::size_t>(cy * size_ + cx)]};
  };
  const ValuedAction nearest = tour(x, y, worth, expected, weight, false, nearest_rock);
  const ValuedAction optimal = tour(x, y, worth, expected, weight, false, optimal_next);
  // Checking first: over the rocks some scenario holds good, in the same two orders.
  std::size_t candidates = 0;
  for (int i = 0; i < rocks_; ++i) {
    if (expected[i] > -10.0 * weight * (1.0 - 1e-9)) candidates |= std::size_t{1} << i;
  }
  const ValuedAction nearest_checked = tour(x, y, candidates, expected, weight, true, nearest_rock);
  const ValuedAction optimal_checked = tour(x, y, candidates, expected, weight, true, optimal_next);
  ValuedAction best = optimal.value >= nearest.value ? optimal : nearest;
  for (const ValuedAction& other : {optimal_checked, nearest_checked}) {
    if (other.value > best.value) best = other;
  }
  return best;
}

}  // namespace socnav::planner::despot
