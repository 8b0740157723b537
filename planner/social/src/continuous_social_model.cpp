#include "socnav/planner/continuous_social_model.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/planner/closest_approach.hpp"
#include "socnav/planner/person_report.hpp"

namespace socnav::planner {
namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

}  // namespace

ContinuousSocialModel::ContinuousSocialModel(const ContinuousModelConfig& config)
    : config_(config),
      bin_m_(2.0 * config.window_half_m / kBins),
      time_scale_(config.step_s / config.grid_step_s) {
  // The best a state can hope for: at full speed to the goal, never waiting, never too close.
  const SocialModelConfig& w = config_.social;
  double value = 0.0, discount = 1.0;
  upper_by_steps_[0] = 0.0;
  for (std::size_t steps = 1; steps < upper_by_steps_.size(); ++steps) {
    upper_by_steps_[steps] = value + discount * (time_scale_ * w.step_reward + w.goal_reward);
    value += discount * time_scale_ * w.step_reward;
    discount *= w.discount;
  }
}

bool ContinuousSocialModel::set_path(std::span<const PathSample> samples) {
  if (samples.empty()) return false;
  length_ = std::min(samples.size(), kMaxPath);
  std::copy(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(length_), path_.begin());
  return true;
}

const ContinuousSocialModel::PathSample& ContinuousSocialModel::sample_at(double s_m) const {
  const auto k = static_cast<std::size_t>(
      std::clamp(std::lround(s_m / kSampleSpacingM), 0L, static_cast<long>(length_) - 1));
  return path_[k];
}

void ContinuousSocialModel::position(double s_m, double d_m, double& x_m, double& y_m) const {
  const PathSample& p = sample_at(s_m);
  x_m = p.x_m - d_m * std::sin(p.heading_rad);
  y_m = p.y_m + d_m * std::cos(p.heading_rad);
}

bool ContinuousSocialModel::collides(const State& s, double s_m, double d_m) const {
  double rx = 0.0, ry = 0.0;
  position(s_m, d_m, rx, ry);
  for (const Person& p : s.people) {
    if (!p.present) continue;
    if (std::hypot(p.x_m - rx, p.y_m - ry) < config_.social.collision_radius_m(p.aware != 0))
      return true;
  }
  return false;
}

void ContinuousSocialModel::advance(int action, double s_m, double d_m, double& next_s,
                                    double& next_d) const {
  const double full = config_.speed_mps * config_.step_s;
  double along = 0.0, side = 0.0;
  switch (action) {
    case kGo:
      along = full;
      break;
    case kSlow:
      along = 0.5 * full;
      break;
    case kWait:
      break;
    case kSideLeft:
      along = 0.5 * full;
      side = config_.side_step_m;
      break;
    case kSideRight:
      along = 0.5 * full;
      side = -config_.side_step_m;
      break;
    default:
      break;
  }
  next_s = std::min(s_m + along, path_length_m());
  const PathSample& there = sample_at(next_s);
  next_d = std::clamp(d_m + side, -std::min<double>(there.room_right_m, config_.max_offset_m),
                      std::min<double>(there.room_left_m, config_.max_offset_m));
}

std::uint8_t ContinuousSocialModel::encode(double dx, double dy, bool aware) const {
  const auto bin = [&](double v) {
    return static_cast<int>(std::floor((v + config_.window_half_m) / bin_m_));
  };
  const int bi = bin(dx), bj = bin(dy);
  if (bi < 0 || bj < 0 || bi >= kBins || bj >= kBins) return kNotReported;
  return static_cast<std::uint8_t>((bi * kBins + bj) | (aware ? 0x80 : 0));
}

bool ContinuousSocialModel::step(State& s, despot::StepRandom& rng, int action, double& reward,
                                 despot::Observation& obs) const {
  const SocialModelConfig& w = config_.social;
  double next_s = 0.0, next_d = 0.0;
  advance(action, s.s_m, s.d_m, next_s, next_d);
  double rx = 0.0, ry = 0.0, rx0 = 0.0, ry0 = 0.0;
  position(next_s, next_d, rx, ry);
  position(s.s_m, s.d_m, rx0, ry0);
  bool collided = false;
  const double T = config_.step_s;
  const double walk_sigma = config_.deviation_mps * T;
  for (Person& p : s.people) {
    if (!p.present) continue;
    const bool standing = p.vx_mps * p.vx_mps + p.vy_mps * p.vy_mps < 0.04;
    const double sigma = standing ? config_.standing_sigma_m : walk_sigma;
    const double tx = p.x_m + p.vx_mps * T + sigma * rng.normal();
    const double ty = p.y_m + p.vy_mps * T + sigma * rng.normal();
    // An aware person does not step close to where the robot is going: they wait for it.
    const double x0 = p.x_m, y0 = p.y_m;
    if (!(p.aware && std::hypot(tx - rx, ty - ry) < w.aware_radius_m)) {
      p.x_m = static_cast<float>(tx);
      p.y_m = static_cast<float>(ty);
    }
    // Within reach at any moment of the step, not only at its end.
    if (closest_approach({rx0, ry0, rx, ry}, {x0, y0, p.x_m, p.y_m}) <
        w.collision_radius_m(p.aware != 0)) {
      collided = true;
    }
    if (std::abs(p.x_m - rx) > config_.window_half_m ||
        std::abs(p.y_m - ry) > config_.window_half_m)
      p.present = 0;
  }
  s.s_m = static_cast<float>(next_s);
  s.d_m = static_cast<float>(next_d);
  double time_cost = w.step_reward;
  if (action == kWait) time_cost += w.wait_reward;
  if (action == kSlow) time_cost += 0.5 * w.wait_reward;
  if (action == kSideLeft || action == kSideRight)
    time_cost += 0.5 * w.wait_reward + 0.5 * w.step_reward;
  reward = time_scale_ * time_cost;
  if (collided) reward += w.collision_reward;
  const bool done = next_s >= path_length_m() - 1e-6;
  if (done) reward += w.goal_reward;
  obs = 0;
  for (int k = 0; k < kMaxPeople; ++k) {
    const Person& p = s.people[static_cast<std::size_t>(k)];
    std::uint8_t code = kNotReported;
    if (p.present && rng.uniform() >= w.observe_miss) {
      const double dx = p.x_m - rx + config_.observe_sigma_m * rng.normal();
      const double dy = p.y_m - ry + config_.observe_sigma_m * rng.normal();
      const bool aware = (p.aware != 0) != (rng.uniform() < w.awareness_error);
      code = encode(dx, dy, aware);
    }
    obs |= static_cast<despot::Observation>(code) << (8 * k);
  }
  return done;
}

double ContinuousSocialModel::observation_probability(const State& s, int,
                                                      despot::Observation obs) const {
  double rx = 0.0, ry = 0.0;
  position(s.s_m, s.d_m, rx, ry);
  // The chance that the noisy report of the true offset falls in bin b.
  const auto in_bin = [&](int b, double offset) {
    const double lo = -config_.window_half_m + b * bin_m_;
    return normal_cdf((lo + bin_m_ - offset) / config_.observe_sigma_m) -
           normal_cdf((lo - offset) / config_.observe_sigma_m);
  };
  double probability = 1.0;
  for (int k = 0; k < kMaxPeople; ++k) {
    const Person& p = s.people[static_cast<std::size_t>(k)];
    probability *= person_report_probability(
        person_code(obs, k), p.present != 0, p.aware != 0, config_.social, [&](int cell) {
          return in_bin(cell / kBins, p.x_m - rx) * in_bin(cell % kBins, p.y_m - ry);
        });
  }
  return probability;
}

ContinuousSocialModel::State ContinuousSocialModel::sample_initial(despot::StepRandom&) const {
  return State{};
}

double ContinuousSocialModel::upper_bound(const State& s) const {
  const double remaining = path_length_m() - s.s_m;
  if (remaining <= 1e-6) return 0.0;
  const auto steps =
      static_cast<std::size_t>(std::ceil(remaining / (config_.speed_mps * config_.step_s) - 1e-9));
  return upper_by_steps_[std::min(std::max<std::size_t>(steps, 1), kMaxPath)];
}

int ContinuousSocialModel::default_action(
    std::span<const despot::Particle<State>> particles) const {
  // Go; else Slow; else Wait: the fastest move that most of the belief finds clear.
  if (particles.empty()) return kWait;
  const std::size_t stride = (particles.size() + 63) / 64;
  for (int action : {kGo, kSlow}) {
    double blocked = 0.0, total = 0.0;
    for (std::size_t i = 0; i < particles.size(); i += stride) {
      const State& s = particles[i].state;
      double next_s = 0.0, next_d = 0.0;
      advance(action, s.s_m, s.d_m, next_s, next_d);
      total += particles[i].weight;
      if (collides(s, next_s, next_d)) blocked += particles[i].weight;
    }
    if (blocked <= 0.5 * total) return action;
  }
  return kWait;
}

}  // namespace socnav::planner
