#pragma once
// The floor both games of tag are played on (Tag, Pineau, Gordon & Thrun 2003; LaserTag, Somani
// et al. 2013) and the rules they share: the robot moves N, S, E or W (a move into a wall or an
// obstacle leaves it where it is) or tags; -1 per move, +10 for a tag in the opponent's cell (the
// episode ends), -10 for a tag elsewhere. The opponent moves away from the robot in x with
// probability 0.4, away in y with 0.4 (either way at random when level), and stays with 0.2; a
// blocked move leaves it where it is.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/planner/despot/despot_model.hpp"

namespace socnav::planner::despot {

struct TagActions {
  enum Action : int { kNorth, kSouth, kEast, kWest, kTag, kActionCount };
};

class TagFloor : public TagActions {
 public:
  static constexpr int kMaxSide = 16;
  static constexpr int kMaxCells = 80;  // 7 x 11 = 77
  static constexpr double kDiscount = 0.95;

  // `rows` holds `height` rows of `width` characters, y = 0 first: '#' is blocked, anything else
  // free. Init only. False when the floor does not fit the capacities.
  bool build(int width, int height, std::string_view rows);

  int cell_count() const { return cell_count_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int cell_at(int x, int y) const {
    return x < 0 || y < 0 || x >= width_ || y >= height_ ? -1 : index_[y][x];
  }
  int x_of(int cell) const { return cells_[cell][0]; }
  int y_of(int cell) const { return cells_[cell][1]; }
  int move(int cell, int action) const {
    return action >= 0 && action < 4 ? moves_[cell][action] : cell;
  }
  int distance(int a, int b) const { return distance_[a][b]; }
  // The first move of a shortest path from a to b; kTag when a == b.
  int toward(int a, int b) const { return toward_[a][b]; }

  // The opponent's move as five equally likely outcomes (every probability of the rule is a
  // multiple of 0.2): stays; two outcomes away in x (east and west when level), two in y.
  static constexpr int kOpponentOutcomes = 5;
  int opponent_after(int robot, int opponent, int outcome) const {
    return opponent_next_[robot][opponent][outcome];
  }

  // One step of the game for both players. True when the tag ended it. Inline: the searches'
  // rollouts are mostly this.
  bool play(std::uint8_t& robot, std::uint8_t& opponent, int action, StepRandom& rng,
            double& reward) const {
    if (action == kTag && robot == opponent) {
      reward = 10.0;
      return true;
    }
    reward = action == kTag ? -10.0 : -1.0;
    // The opponent moves away from where the robot is now.
    opponent = static_cast<std::uint8_t>(
        opponent_after(robot, opponent, static_cast<int>(rng.below(kOpponentOutcomes))));
    robot = static_cast<std::uint8_t>(move(robot, action));
    return false;
  }

  // The optimal value of the game if the robot always saw the opponent: the fully observable
  // MDP, solved at build. An upper bound on the value of any belief over these states.
  double upper_bound(int robot, int opponent) const { return seen_value_[robot][opponent]; }
  // That game's optimal move (kTag in the opponent's cell): it corners a fleeing opponent, where
  // a shortest path toward where the opponent is now follows it round.
  int seen_move(int robot, int opponent) const { return seen_move_[robot][opponent]; }

  // Default policies, which read only a set of particles (the agent knows it, never one state).
  // Rollouts apply one action to the whole set, so the policy must still act well on a set that
  // no observation splits.
  // Tag (the robot's cell is shared by every particle): head for the opponent's likeliest cell
  // and tag there. The particles caught there end, and the next likeliest cell is chased: a
  // sweep. The move is the seen game's optimal one for that cell (the mode-MDP policy the DESPOT
  // authors give Tag). The histogram is taken over every particle: a sample of them makes the
  // mode depend on their order, and a rollout steps them all anyway.
  template <typename State>
  int chase_likeliest(std::span<const Particle<State>> particles) const {
    if (particles.empty()) return kTag;
    std::array<double, kMaxCells> mass{};
    for (const auto& p : particles) mass[p.state.opponent] += p.weight;
    int mode = 0;
    for (int c = 1; c < cell_count_; ++c) {
      if (mass[c] > mass[mode]) mode = c;
    }
    return seen_move_[particles[0].state.robot][mode];
  }
  // LaserTag (the robot's own cell differs among particles): each of at most 64 particles votes
  // for the first move toward its opponent, or the tag where the two share a cell.
  template <typename State>
  int chase_by_vote(std::span<const Particle<State>> particles) const {
    if (particles.empty()) return kTag;
    std::array<double, kActionCount> votes{};
    const std::size_t stride = (particles.size() + 63) / 64;
    for (std::size_t i = 0; i < particles.size(); i += stride) {
      const State& s = particles[i].state;
      votes[toward_[s.robot][s.opponent]] += particles[i].weight;
    }
    int best = 0;
    for (int a = 1; a < kActionCount; ++a) {
      if (votes[a] > votes[best]) best = a;
    }
    return best;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  int cell_count_ = 0;
  std::array<std::array<std::int8_t, 2>, kMaxCells> cells_{};
  std::array<std::array<std::int16_t, kMaxSide>, kMaxSide> index_{};
  std::array<std::array<std::uint8_t, 4>, kMaxCells> moves_{};  // cell after N, S, E, W
  std::array<std::array<std::uint8_t, kMaxCells>, kMaxCells> distance_{};
  std::array<std::array<std::int8_t, kMaxCells>, kMaxCells> toward_{};
  std::array<std::array<std::array<std::uint8_t, kOpponentOutcomes>, kMaxCells>, kMaxCells>
      opponent_next_{};
  std::array<std::array<float, kMaxCells>, kMaxCells> seen_value_{};
  std::array<std::array<std::int8_t, kMaxCells>, kMaxCells> seen_move_{};
  void tabulate_opponent();
  void solve_seen_game();
};

}  // namespace socnav::planner::despot
