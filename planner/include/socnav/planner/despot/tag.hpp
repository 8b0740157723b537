#pragma once
// Tag (Pineau, Gordon & Thrun, IJCAI 2003): a robot on a 29-cell map must tag an opponent that
// moves away from it. The robot sees its own cell, and whether the opponent shares it.
// Actions N, S, E, W, Tag; -1 per move, +10 for a tag in the opponent's cell (the episode ends),
// -10 for a tag elsewhere; discount 0.95. The opponent moves away in x with probability 0.4,
// away in y with 0.4 (either way at random when level), stays with 0.2; a blocked move stays.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/planner/despot/despot_model.hpp"

namespace socnav::planner::despot {

class Tag {
 public:
  static constexpr int kCells = 29;
  enum Action : int { kNorth, kSouth, kEast, kWest, kTag, kActionCount };

  struct State {
    std::uint8_t robot = 0;
    std::uint8_t opponent = 0;
  };

  Tag();

  int num_actions() const { return kActionCount; }
  double discount() const { return 0.95; }
  bool step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const;
  double observation_probability(const State& s, int action, Observation obs) const;
  State sample_initial(StepRandom& rng) const;
  // The initial belief of an episode that starts in `truth`: the robot's cell is known.
  State initial_belief_particle(const State& truth, StepRandom& rng) const;
  double upper_bound(const State& s) const;
  int default_action(std::span<const Particle<State>> particles) const;

  // Map geometry, for tests: the cell at (x, y) or -1, and a cell's coordinates.
  int cell_at(int x, int y) const;
  int x_of(int cell) const { return cells_[cell][0]; }
  int y_of(int cell) const { return cells_[cell][1]; }
  int distance(int a, int b) const { return distance_[a][b]; }
  int move(int cell, int action) const {
    return action >= 0 && action < 4 ? moves_[cell][action] : cell;
  }
  static Observation observe(const State& s);

 private:
  std::array<std::array<std::int8_t, 2>, kCells> cells_{};
  std::array<std::array<std::uint8_t, kCells>, kCells> distance_{};  // shortest moves
  std::array<std::array<std::int8_t, kCells>, kCells> toward_{};     // first move a -> b
  std::array<std::array<std::uint8_t, 4>, kCells> moves_{};          // cell after N, S, E, W
  std::array<double, 64> upper_by_distance_{};
};

}  // namespace socnav::planner::despot
