#include "socnav/planner/despot/tag.hpp"

namespace socnav::planner::despot {

Tag::Tag() {
  // Rows 0 and 1 span x = 0..9; rows 2 to 4 only x = 5..7: 20 + 9 = 29 cells.
  constexpr std::string_view kRows =
      ".........."
      ".........."
      "#####...##"
      "#####...##"
      "#####...##";
  floor_.build(10, 5, kRows);  // fits the capacities by construction
}

Observation Tag::observe(const State& s) {
  return static_cast<Observation>(s.robot) * 2 + (s.robot == s.opponent ? 1 : 0);
}

bool Tag::step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const {
  const bool tagged = floor_.play(s.robot, s.opponent, action, rng, reward);
  obs = observe(s);
  return tagged;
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

}  // namespace socnav::planner::despot
