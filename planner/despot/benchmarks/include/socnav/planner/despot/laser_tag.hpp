#pragma once
// LaserTag (Somani, Ye, Hsu & Lee, NIPS 2013): Tag's game (TagFloor's rules) on a 7 x 11 grid with
// obstacles in 8 cells, played by a robot that does not know where it starts (uniform over the
// free cells) and sees only a laser: in each of 8 directions (N, S, E, W, NE, SE, SW, NW) the
// distance to the nearest wall, obstacle or the opponent, with noise of standard deviation 2.5
// cells, discretised to whole cells. When the robot shares the opponent's cell it sees that
// instead. The noise folds toward the robot: a reading is never longer than the true range (a beam
// may return early, never late), which is how the authors' released model reads the paper's
// "normal distribution centred at the true distance" and what their published figures used.
// The paper places the obstacles in 8 random cells; here they are drawn from a fixed seed (and
// redrawn until the free cells are connected), so every run plays the same map.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/despot/tag_floor.hpp"

namespace socnav::planner::despot {

class LaserTag : public TagActions {
 public:
  static constexpr int kWidth = 11;
  static constexpr int kHeight = 7;
  static constexpr int kObstacles = 8;
  static constexpr int kBeams = 8;
  static constexpr double kNoiseSigma = 2.5;
  static constexpr std::uint64_t kLayoutSeed = 2013;
  static constexpr int kBitsPerReading = 4;  // readings 0..15; the longest range is 11 cells
  static constexpr int kMaxReadings = 1 << kBitsPerReading;
  static constexpr Observation kSameCell = Observation{1} << (kBeams * kBitsPerReading);

  struct State {
    std::uint8_t robot = 0;
    std::uint8_t opponent = 0;
  };

  explicit LaserTag(std::uint64_t layout_seed = kLayoutSeed);

  int num_actions() const { return kActionCount; }
  double discount() const { return TagFloor::kDiscount; }
  bool step(State& s, StepRandom& rng, int action, double& reward, Observation& obs) const;
  double observation_probability(const State& s, int action, Observation obs) const;
  State sample_initial(StepRandom& rng) const;
  // The robot knows nothing of the episode's start: a draw from the uniform initial belief.
  State initial_belief_particle(const State&, StepRandom& rng) const { return sample_initial(rng); }
  double upper_bound(const State& s) const { return floor_.upper_bound(s.robot, s.opponent); }
  int default_action(std::span<const Particle<State>> particles) const {
    return floor_.chase_by_vote(particles);
  }

  const TagFloor& floor() const { return floor_; }
  bool blocked(int x, int y) const { return floor_.cell_at(x, y) < 0; }
  // Cells a beam travels from the robot to the first blocked cell or the opponent (at least 1).
  int range_steps(const State& s, int beam) const;
  // P(reading | a beam of `steps` cells), straight or diagonal.
  double reading_probability(int beam, int steps, int reading) const {
    return reading_pmf_[is_diagonal(beam)][steps][reading];
  }
  static int reading(Observation obs, int beam) {
    return static_cast<int>((obs >> (beam * kBitsPerReading)) & (kMaxReadings - 1));
  }
  static bool is_diagonal(int beam) { return beam >= 4; }

 private:
  TagFloor floor_;
  std::array<std::array<std::uint8_t, kBeams>, TagFloor::kMaxCells> wall_steps_{};
  using Pmf = std::array<std::array<double, kMaxReadings>, TagFloor::kMaxSide + 1>;
  std::array<Pmf, 2> reading_pmf_{};  // [diagonal][steps][reading]
  std::array<Pmf, 2> reading_cdf_{};
};

}  // namespace socnav::planner::despot
