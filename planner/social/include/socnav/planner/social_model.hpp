#pragma once
// The social navigation POMDP of the paper's section III-D, as a DESPOT model. The robot goes
// along its global path cell by cell; the people near it (at most kMaxPeople, in the local window
// of 10 x 10 cells around the robot) walk on the grid and are aware of the robot or not.
//   State: the robot's index along the path; per person: cell, velocity in cells per step,
//          awareness, and whether it is still in the window.
//   Actions: Go (one path cell on) and Wait (stay). Avoid is the executive's: after the robot
//          has waited for a set time it replans around the people (not part of this model).
//   Transitions: an aware person does not step into the robot's next cell (yields); an unaware one
//          walks on with its velocity, or at random when it has none, with a random deviation;
//          people who leave the window are gone.
//   Observations: each person's cell as the tracker reports it (exact, or a neighbour cell, or
//          missed) and its awareness estimate, right or wrong with the estimator's error rates.
//   Reward: w_g R_goal + w_c R_col + w_t R_time: the goal reached; a collision when the robot
//          ends a step within rho of a person, rho = R_aware for an aware person and R_non_aware
//          (larger) for one who is not (the paper prints the formula with G's sign inverted: an
//          unaware person is the one to keep away from, as its text says); each step, and each
//          wait, costs time.
//   Beyond the paper: an unaware person on a course (two cells or more a step) is kept R_walker
//          away, between the two. R_non_aware's extra reach stands for not knowing where someone
//          who has not seen the robot steps next; a walker's course is followed, and swept through
//          each step, and with R_non_aware round that sweep the robot stood for walkers who would
//          pass well clear of it (a walker who never yields walks into a robot that stands in
//          their way). The ends of a step are whole cells apart (0.75, 1.06, 1.5 m...), so
//          between 1.06 and 1.5 m R_walker tells only within the sweep.
#include <array>
#include <cstdint>
#include <span>

#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/grid_cell.hpp"

namespace socnav::planner {

struct SocialModelConfig {
  double cell_m = 0.75;
  double discount = 0.95;
  // The authors' prototype: goal +2000, step -2, waiting -100, collision -4000.
  double goal_reward = 2000.0;
  double step_reward = -2.0;
  double wait_reward = -100.0;
  double collision_reward = -4000.0;
  double aware_radius_m = 0.75;     // R_aware: an aware person lets the robot pass close
  double non_aware_radius_m = 1.5;  // R_non_aware
  double walker_radius_m = 1.1;     // R_walker: an unaware person on a course
  double deviation = 0.2;           // chance an unaware person steps to a neighbour of its course
  double observe_exact = 0.8;       // the tracker's cell is the true one; else a 4-neighbour
  double observe_miss = 0.05;       // a present person not reported
  double awareness_error = 0.1;     // false-positive and false-negative rate of G

  // rho of the collision penalty round a person: R_aware or R_non_aware.
  double collision_radius_m(bool aware) const {
    return aware ? aware_radius_m : non_aware_radius_m;
  }
};

class SocialModel {
 public:
  static constexpr int kMaxPeople = 8;
  static constexpr int kWindowHalf = 5;  // the 10 x 10 window: cells within 5 of the robot
  static constexpr std::size_t kMaxPath = 2048;
  enum Action : int { kGo, kWait, kActionCount };

  struct Person {
    std::int16_t i = 0, j = 0;   // grid cell
    std::int8_t vi = 0, vj = 0;  // cells per step
    std::uint8_t aware = 0;
    std::uint8_t present = 0;
  };
  struct State {
    std::int16_t index = 0;  // along the path
    std::array<Person, kMaxPeople> people{};
  };

  explicit SocialModel(const SocialModelConfig& config = {});
  // The global path in grid cells, from the robot's cell to the goal (init of each plan).
  bool set_path(std::span<const GridCell> cells);
  std::size_t path_length() const { return path_length_; }
  GridCell cell_at(int index) const;

  int num_actions() const { return kActionCount; }
  double discount() const { return config_.discount; }
  bool step(State& s, despot::StepRandom& rng, int action, double& reward,
            despot::Observation& obs) const;
  double observation_probability(const State& s, int action, despot::Observation obs) const;
  State sample_initial(despot::StepRandom& rng) const;
  double upper_bound(const State& s) const;
  int default_action(std::span<const despot::Particle<State>> particles) const;

  // The observation the tracker would give for `s` if it saw everything exactly.
  despot::Observation exact_observation(const State& s) const;
  // Whether the robot at path index `index` is within rho of a person of `s`.
  bool collides(const State& s, int index) const;
  // rho round `p`: R_aware, R_walker or R_non_aware.
  double collision_radius_m(const Person& p) const;
  // Walking at least two cells a step: followed along a course, not a standing person's noise.
  static bool on_course(const Person& p);
  const SocialModelConfig& config() const { return config_; }

 private:
  std::uint8_t encode_person(const Person& p, GridCell robot, bool aware) const;

  SocialModelConfig config_;
  std::array<GridCell, kMaxPath> path_{};
  std::size_t path_length_ = 0;
  std::array<double, kMaxPath + 1> upper_by_remaining_{};
};

}  // namespace socnav::planner
