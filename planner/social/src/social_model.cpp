#include "socnav/planner/social_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "socnav/planner/closest_approach.hpp"
#include "socnav/planner/person_report.hpp"

namespace socnav::planner {
namespace {

constexpr int kDi[4] = {1, -1, 0, 0};
constexpr int kDj[4] = {0, 0, 1, -1};

}  // namespace

SocialModel::SocialModel(const SocialModelConfig& config) : config_(config) {
  // The best a state can hope for: straight to the goal, never waiting, never too close.
  double value = 0.0, discount = 1.0;
  upper_by_remaining_[0] = 0.0;
  for (std::size_t remaining = 1; remaining < upper_by_remaining_.size(); ++remaining) {
    upper_by_remaining_[remaining] = value + discount * (config_.step_reward + config_.goal_reward);
    value += discount * config_.step_reward;
    discount *= config_.discount;
  }
}

bool SocialModel::set_path(std::span<const GridCell> cells) {
  if (cells.empty() || cells.size() > kMaxPath) return false;
  std::copy(cells.begin(), cells.end(), path_.begin());
  path_length_ = cells.size();
  return true;
}

GridCell SocialModel::cell_at(int index) const {
  if (path_length_ == 0) return {};
  return path_[static_cast<std::size_t>(
      std::clamp<int>(index, 0, static_cast<int>(path_length_) - 1))];
}

bool SocialModel::collides(const State& s, int index) const {
  const GridCell robot = cell_at(index);
  for (const Person& p : s.people) {
    if (!p.present) continue;
    const double d = config_.cell_m * std::hypot(p.i - robot.i, p.j - robot.j);
    if (d < collision_radius_m(p)) return true;
  }
  return false;
}

bool SocialModel::on_course(const Person& p) {
  return std::max(std::abs(p.vi), std::abs(p.vj)) >= 2;
}

double SocialModel::collision_radius_m(const Person& p) const {
  if (p.aware == 0 && on_course(p)) return config_.walker_radius_m;
  return config_.collision_radius_m(p.aware != 0);
}

std::uint8_t SocialModel::encode_person(const Person& p, GridCell robot, bool aware) const {
  const int di = p.i - robot.i, dj = p.j - robot.j;
  if (std::abs(di) > kWindowHalf || std::abs(dj) > kWindowHalf) return kNotReported;
  const int cell = (di + kWindowHalf) * (2 * kWindowHalf + 1) + (dj + kWindowHalf);  // 0..120
  return static_cast<std::uint8_t>(cell | (aware ? 0x80 : 0));
}

despot::Observation SocialModel::exact_observation(const State& s) const {
  const GridCell robot = cell_at(s.index);
  despot::Observation obs = 0;
  for (int k = 0; k < kMaxPeople; ++k) {
    const Person& p = s.people[static_cast<std::size_t>(k)];
    const std::uint8_t code = p.present ? encode_person(p, robot, p.aware != 0) : kNotReported;
    obs |= static_cast<despot::Observation>(code) << (8 * k);
  }
  return obs;
}

bool SocialModel::step(State& s, despot::StepRandom& rng, int action, double& reward,
                       despot::Observation& obs) const {
  const int last = static_cast<int>(path_length_) - 1;
  const int next = action == kGo ? std::min(s.index + 1, last) : s.index;
  const GridCell robot = cell_at(next);
  const GridCell robot_was = cell_at(s.index);
  bool collided = false;
  for (Person& p : s.people) {
    if (!p.present) continue;
    int ti = p.i + p.vi, tj = p.j + p.vj;
    if (p.vi == 0 && p.vj == 0 && rng.below(2) == 0) {  // no course: a random step, half the time
      ti += static_cast<int>(rng.below(3)) - 1;
      tj += static_cast<int>(rng.below(3)) - 1;
    }
    if (rng.uniform() < config_.deviation) {
      ti += static_cast<int>(rng.below(3)) - 1;
      tj += static_cast<int>(rng.below(3)) - 1;
    }
    bool yielded = false;
    if (p.aware && ti == robot.i && tj == robot.j) {  // an aware person yields the robot's cell
      ti = p.i;
      tj = p.j;
      yielded = true;
    }
    // Within reach at any moment of the step, not only at its end: a walker on a course of two or
    // three cells a step can pass through the robot between the ends, so that course is swept.
    // The random shuffle and deviation are where the person may be at the end (a cell's
    // uncertainty, not a walk), and a one-cell course is mostly a standing person's velocity
    // noise (sweeping it kept the robot from passing anyone standing near its way): for them
    // the end alone counts.
    double least = std::hypot(ti - robot.i, tj - robot.j);
    if (!yielded && on_course(p)) {
      least = std::min(
          least,
          closest_approach({1.0 * robot_was.i, 1.0 * robot_was.j, 1.0 * robot.i, 1.0 * robot.j},
                           {1.0 * p.i, 1.0 * p.j, 1.0 * (p.i + p.vi), 1.0 * (p.j + p.vj)}));
    }
    if (config_.cell_m * least < collision_radius_m(p)) collided = true;
    p.i = static_cast<std::int16_t>(ti);
    p.j = static_cast<std::int16_t>(tj);
    if (std::abs(ti - robot.i) > kWindowHalf || std::abs(tj - robot.j) > kWindowHalf) p.present = 0;
  }
  s.index = static_cast<std::int16_t>(next);
  reward = config_.step_reward + (action == kWait ? config_.wait_reward : 0.0);
  if (collided) reward += config_.collision_reward;
  if (next >= last) {
    reward += config_.goal_reward;
    obs = exact_observation(s);
    return true;
  }
  // What the tracker reports: sometimes nothing, sometimes the neighbour cell, and G wrong now
  // and then.
  obs = 0;
  for (int k = 0; k < kMaxPeople; ++k) {
    const Person& p = s.people[static_cast<std::size_t>(k)];
    std::uint8_t code = kNotReported;
    if (p.present && rng.uniform() >= config_.observe_miss) {
      Person seen = p;
      if (rng.uniform() >= config_.observe_exact) {
        const std::uint32_t d = rng.below(4);
        seen.i = static_cast<std::int16_t>(seen.i + kDi[d]);
        seen.j = static_cast<std::int16_t>(seen.j + kDj[d]);
      }
      const bool aware = (p.aware != 0) != (rng.uniform() < config_.awareness_error);
      code = encode_person(seen, robot, aware);
    }
    obs |= static_cast<despot::Observation>(code) << (8 * k);
  }
  return false;
}

double SocialModel::observation_probability(const State& s, int, despot::Observation obs) const {
  const GridCell robot = cell_at(s.index);
  double probability = 1.0;
  for (int k = 0; k < kMaxPeople; ++k) {
    const Person& p = s.people[static_cast<std::size_t>(k)];
    probability *= person_report_probability(
        person_code(obs, k), p.present != 0, p.aware != 0, config_, [&](int cell) {
          const int di = cell / (2 * kWindowHalf + 1) - kWindowHalf,
                    dj = cell % (2 * kWindowHalf + 1) - kWindowHalf;
          const int off = std::abs(robot.i + di - p.i) + std::abs(robot.j + dj - p.j);
          return off == 0   ? config_.observe_exact
                 : off == 1 ? (1.0 - config_.observe_exact) / 4.0
                            : 0.0;
        });
  }
  return probability;
}

SocialModel::State SocialModel::sample_initial(despot::StepRandom&) const {
  return State{};
}

double SocialModel::upper_bound(const State& s) const {
  const int remaining = static_cast<int>(path_length_) - 1 - s.index;
  if (remaining <= 0) return 0.0;
  return upper_by_remaining_[static_cast<std::size_t>(std::min<int>(remaining, kMaxPath))];
}

int SocialModel::default_action(std::span<const despot::Particle<State>> particles) const {
  // Go, unless most of the belief has someone within reach of the next cell right now.
  if (particles.empty()) return kWait;
  double blocked = 0.0, total = 0.0;
  const std::size_t stride = (particles.size() + 63) / 64;
  for (std::size_t i = 0; i < particles.size(); i += stride) {
    const State& s = particles[i].state;
    total += particles[i].weight;
    if (collides(s, s.index + 1)) blocked += particles[i].weight;
  }
  return blocked > 0.5 * total ? kWait : kGo;
}

}  // namespace socnav::planner
