#pragma once
// The continuous variant (beyond the paper): the robot's place and offset along the smoothed path
// sampled every 0.1 m with the room the map leaves beside it, and the people in metres; Go,
// Slow, Wait and side-steps.
#include <memory>

#include "socnav/planner/continuous_social_model.hpp"
#include "socnav/planner/social_planner_config.hpp"
#include "socnav/planner/social_strategy.hpp"

namespace socnav::planner {

class ContinuousSocialStrategy final : public SocialStrategy {
 public:
  static constexpr std::size_t kMaxSamples = 4096;  // the whole path, 409.6 m

  hal::Status init(const SocialPlannerConfig& config, const despot::SolverConfig& solver);
  void reset() override;
  void prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                    std::uint32_t path_version) override;
  bool build_scenarios(const CellFrame& frame, std::span<const GridCell> path,
                       std::uint32_t plan_id, const hal::Odometry& pose,
                       std::span<const PeopleBelief::Hypothesis> drawn) override;
  bool decide(const SearchBudget& budget, hal::Random& rng, SocialDecision& d) override;

 private:
  SocialPlannerConfig config_;
  std::unique_ptr<ContinuousSocialModel> model_;
  std::unique_ptr<despot::Solver<ContinuousSocialModel>> solver_;
  std::unique_ptr<ContinuousSocialModel::State[]> scenarios_;
  std::unique_ptr<ContinuousSocialModel::PathSample[]> samples_;
  std::size_t sample_count_ = 0;
  std::size_t sample_index_ = 0;
  std::uint32_t samples_version_ = 0xFFFFFFFF;  // the path the samples were taken from
  bool fresh_samples_ = false;                  // not yet searched for the robot's place
  double offset_m_ = 0.0;                       // the robot's offset from the path now
  double offset_target_m_ = 0.0;                // the offset asked of the control stage
};

}  // namespace socnav::planner
