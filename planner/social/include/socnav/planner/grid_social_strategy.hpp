#pragma once
// The paper's social POMDP on the planning grid (0.75 m cells): the robot's index on the grid
// path, and per person a cell, a course in cells per step and the awareness; Go or Wait.
#include <memory>

#include "socnav/planner/social_model.hpp"
#include "socnav/planner/social_planner_config.hpp"
#include "socnav/planner/social_strategy.hpp"

namespace socnav::planner {

class GridSocialStrategy final : public SocialStrategy {
 public:
  hal::Status init(const SocialPlannerConfig& config, const despot::SolverConfig& solver);
  void reset() override;
  void prepare_path(const SmoothPath&, const ObstacleMap&, std::uint32_t) override {}
  bool build_scenarios(const CellFrame& frame, std::span<const GridCell> path,
                       std::uint32_t plan_id, const hal::Odometry& pose,
                       std::span<const PeopleBelief::Hypothesis> drawn) override;
  bool decide(const SearchBudget& budget, hal::Random& rng, SocialDecision& d) override;
  int path_index() const { return path_index_; }

 private:
  SocialPlannerConfig config_;
  std::unique_ptr<SocialModel> model_;
  std::unique_ptr<despot::Solver<SocialModel>> solver_;
  std::unique_ptr<SocialModel::State[]> scenarios_;
  std::uint32_t plan_id_ = 0xFFFFFFFF;
  int path_index_ = 0;
};

}  // namespace socnav::planner
