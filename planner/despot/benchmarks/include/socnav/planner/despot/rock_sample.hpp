#pragma once
// RockSample(n, k) (Smith & Simmons, UAI 2004): a rover on an n x n grid with k rocks of unknown
// value. Actions N, S, E, W, Sample, and Check(i) for each rock, whose noisy sensor answers good
// or bad correctly with probability (1 + 2^(-d / d0)) / 2 at distance d (d0 = 20). Sampling a
// good rock gives +10 and makes it bad, a bad one -10, sampling where there is no rock -100;
// leaving by the east edge gives +10 and ends the episode; a move off another edge -100 (the
// rover stays). Discount 0.95. The layouts of RS(7,8) and RS(11,11) are the instances the
// literature's figures use; RS(15,15) is the one the DESPOT authors' released code draws (see
// rock_sample.cpp), with the start at (0, 7).
#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <vector>

#include "socnav/hal/result.hpp"
#include "socnav/planner/despot/despot_model.hpp"

namespace socnav::planner::despot {

class RockSample {
 public:
  static constexpr int kMaxRocks = 16;
  static constexpr int kMaxSide = 16;  // the grid's side, at most
  enum Action : int { kNorth, kSouth, kEast, kWest, kSample, kFirstCheck };
  enum : Observation { kNone = 0, kGood = 1, kBad = 2 };

  struct State {
    std::int8_t x = 0;
    std::int8_t y = 0;
    std::uint16_t good = 0;  // bit i: rock i is good
  };

  // size and rocks: 7/8, 11/11 or 15/15.
  // Solves the known-rocks MDP for the upper bound: init only (RS(15,15): 7.4 M values).
  static hal::Result<RockSample> make(int size, int rocks);

  int num_actions() const { return kFirstCheck + rocks_; }
  double discount() const { return 0.95; }
  // Inline: the solver calls it for every particle of every expansion (most of its time).
  bool step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const;
  double observation_probability(const State& s, int action, Observation obs) const;
  State sample_initial(StepRandom& rng) const;
  State initial_belief_particle(const State& truth, StepRandom& rng) const;
  double upper_bound(const State& s) const;
  ValuedAction analytic_default(std::span<const Particle<State>> particles) const;
  int default_action(std::span<const Particle<State>> particles) const {
    return analytic_default(particles).action;
  }

  int size() const { return size_; }
  int rocks() const { return rocks_; }
  int rock_x(int i) const { return rock_[i][0]; }
  int rock_y(int i) const { return rock_[i][1]; }
  int rock_at(int x, int y) const {
    if (x < 0 || y < 0 || x >= size_ || y >= size_) return -1;
    return rock_at_[static_cast<std::size_t>(y * kMaxSide + x)];
  }
  double check_accuracy(const State& s, int rock) const;

 private:
  int size_ = 7;
  int rocks_ = 8;
  int start_x_ = 0;
  int start_y_ = 3;
  std::array<std::array<std::int8_t, 2>, kMaxRocks> rock_{};
  std::array<double, 64> discount_pow_{};  // gamma^d for the short distances of the grid
  std::array<std::array<double, kMaxSide>, kMaxSide> accuracy_{};  // by |dx|, |dy|
  std::array<std::int8_t, kMaxSide * kMaxSide> rock_at_{};         // by cell; -1: none
  // The optimal value with the rocks known (the MDP the hidden state reduces to), for each
  // rover cell and set of good rocks: the upper bound. Shared, as copies of the model share it.
  std::shared_ptr<const std::vector<float>> known_rocks_value_;
  // The rock that optimum goes to next from each cell and set (kExitNext: it leaves): the tour
  // of the default policy. RS(15,15): 7.4 MB.
  static constexpr std::int8_t kExitNext = -1;
  std::shared_ptr<const std::vector<std::int8_t>> known_rocks_next_;
  static double accuracy_off_grid(int dx, int dy);
  void solve_known_rocks();
  // Each rock's expected reward for a sample under the particles (+10 good, -10 bad, weighted),
  // and their total weight.
  void expected_sample_rewards(std::span<const Particle<State>> particles,
                               std::array<double, kMaxRocks>& expected, double& weight) const;
  int move_toward(int x, int y, int rock, int there) const;
  template <typename NextRock>
  ValuedAction tour(int x, int y, std::size_t left, const std::array<double, kMaxRocks>& expected,
                    double weight, bool learn, NextRock&& next_rock) const;
};

inline double RockSample::check_accuracy(const State& s, int rock) const {
  const int dx = std::abs(s.x - rock_[rock][0]), dy = std::abs(s.y - rock_[rock][1]);
  if (dx < kMaxSide && dy < kMaxSide) {
    return accuracy_[static_cast<std::size_t>(dx)][static_cast<std::size_t>(dy)];
  }
  return accuracy_off_grid(dx, dy);  // only a test asks
}

inline bool RockSample::step(State& s, StepRandom& rng, int action, double& reward,
                             Observation& obs) const {
  obs = kNone;
  reward = 0.0;
  switch (action) {
    case kNorth:
    case kSouth:
    case kWest: {
      const int nx = s.x + (action == kWest ? -1 : 0);
      const int ny = s.y + (action == kNorth ? 1 : action == kSouth ? -1 : 0);
      if (nx < 0 || ny < 0 || ny >= size_) {
        reward = -100.0;
      } else {
        s.x = static_cast<std::int8_t>(nx);
        s.y = static_cast<std::int8_t>(ny);
      }
      return false;
    }
    case kEast:
      if (s.x + 1 == size_) {
        reward = 10.0;
        return true;
      }
      ++s.x;
      return false;
    case kSample: {
      const int rock = rock_at(s.x, s.y);
      if (rock < 0) {
        reward = -100.0;
      } else if ((s.good >> rock) & 1u) {
        reward = 10.0;
        s.good = static_cast<std::uint16_t>(s.good & ~(1u << rock));
      } else {
        reward = -10.0;
      }
      return false;
    }
    default: {
      const int rock = action - kFirstCheck;
      const bool good = (s.good >> rock) & 1u;
      const bool correct = rng.uniform() < check_accuracy(s, rock);
      obs = (good == correct) ? kGood : kBad;
      return false;
    }
  }
}

}  // namespace socnav::planner::despot
