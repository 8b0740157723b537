#pragma once
// What the DESPOT solver asks of a POMDP model (Somani, Ye, Hsu & Lee, NIPS 2013; Ye et al.,
// JAIR 2017): a deterministic simulative model driven by random numbers, so that a scenario (a
// start state and a stream of random numbers) fixes a whole trajectory for a policy.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <span>

namespace socnav::planner::despot {

using Observation = std::uint64_t;

// The random numbers one step of one scenario consumes: a small generator (SplitMix64, Vigna)
// seeded from the scenario's stream entry for that depth, so a model may draw as many numbers as
// its step needs and still be deterministic in the scenario.
class StepRandom {
 public:
  explicit StepRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next_u64() >> 32) * n) >> 32);
  }
  // Standard normal (Box-Muller; one of the pair, so each call consumes two numbers).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

template <typename State>
struct Particle {
  State state;
  double weight = 0.0;
  std::uint32_t scenario = 0;
};

struct ValuedAction {
  int action = 0;
  double value = 0.0;
};

// A model:
//   State                         trivially copyable
//   num_actions()                 |A|
//   discount()                    gamma
//   step(s, rng, a, reward, obs)  advances s in place; true when s became terminal
//   observation_probability(s, a, obs)   Z(s, a, obs) for the state reached by a
//   sample_initial(rng)           a draw from the initial belief
//   upper_bound(s)                an upper bound on the optimal value from s (hindsight)
//   default_action(particles)     the default policy: one action for a set of particles (it may
//                                 depend on the set, which the agent knows, never on one state)
// and optionally
//   analytic_default(particles)   the default policy's action and its exact weighted value,
//                                 when the model can compute it without simulating
template <typename M>
concept Model = requires(const M& m, typename M::State& s, const typename M::State& cs,
                         StepRandom& rng, double& reward, Observation& obs,
                         std::span<const Particle<typename M::State>> particles) {
  { m.num_actions() } -> std::convertible_to<int>;
  { m.discount() } -> std::convertible_to<double>;
  { m.step(s, rng, 0, reward, obs) } -> std::same_as<bool>;
  { m.observation_probability(cs, 0, obs) } -> std::convertible_to<double>;
  { m.sample_initial(rng) } -> std::same_as<typename M::State>;
  { m.upper_bound(cs) } -> std::convertible_to<double>;
  { m.default_action(particles) } -> std::convertible_to<int>;
};

template <typename M>
concept HasAnalyticDefault = requires(const M& m,
                                      std::span<const Particle<typename M::State>> particles) {
  { m.analytic_default(particles) } -> std::same_as<ValuedAction>;
};

}  // namespace socnav::planner::despot
