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
