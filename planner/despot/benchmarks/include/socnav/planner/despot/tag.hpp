#pragma once
// Tag (Pineau, Gordon & Thrun, IJCAI 2003): a robot on a 29-cell map must tag an opponent that
// moves away from it (the rules are TagFloor's). The robot sees its own cell, and whether the
// opponent shares it. Discount 0.95.
#include <cstdint>
#include <span>

#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/despot/tag_floor.hpp"

namespace socnav::planner::despot {

class Tag : public TagActions {
 public:
  static constexpr int kCells = 29;

  struct State {
    std::uint8_t robot = 0;
    std::uint8_t opponent = 0;
  };

  Tag();

  int num_actions() const { return kActionCount; }
  double discount() const { return TagFloor::kDiscount; }
  bool step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const {
    const bool tagged = floor_.play(s.robot, s.opponent, action, rng, reward);
    obs = observe(s);
    return tagged;
  }
  double observation_probability(const State& s, int action, Observation obs) const;
  State sample_initial(StepRandom& rng) const;
  // The initial belief of an episode that starts in `truth`: the robot's cell is known.
  State initial_belief_particle(const State& truth, StepRandom& rng) const;
  double upper_bound(const State& s) const { return floor_.upper_bound(s.robot, s.opponent); }
  int default_action(std::span<const Particle<State>> particles) const {
    return floor_.chase_likeliest(particles);
  }

  const TagFloor& floor() const { return floor_; }
  // Map geometry, for tests.
  int cell_at(int x, int y) const { return floor_.cell_at(x, y); }
  int x_of(int cell) const { return floor_.x_of(cell); }
  int y_of(int cell) const { return floor_.y_of(cell); }
  int distance(int a, int b) const { return floor_.distance(a, b); }
  int move(int cell, int action) const { return floor_.move(cell, action); }
  static Observation observe(const State& s) {
    return static_cast<Observation>(s.robot) * 2 + (s.robot == s.opponent ? 1 : 0);
  }

 private:
  TagFloor floor_;
};

}  // namespace socnav::planner::despot
