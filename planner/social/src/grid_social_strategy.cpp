#include "socnav/planner/grid_social_strategy.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {
namespace {

// Slower than this, a person is standing (people walk at 0.4 m/s and more).
constexpr double kStandingSpeedMps = 0.2;

}  // namespace

hal::Status GridSocialStrategy::init(const SocialPlannerConfig& config,
                                     const despot::SolverConfig& solver) {
  config_ = config;
  model_ = std::make_unique<SocialModel>(config.model);
  solver_ = std::make_unique<despot::Solver<SocialModel>>();
  if (hal::Status ready = solver_->init(*model_, solver); !ready) return ready;
  scenarios_ = std::make_unique<SocialModel::State[]>(config.scenarios);
  reset();
  return hal::Status::success();
}

void GridSocialStrategy::reset() {
  plan_id_ = 0xFFFFFFFF;
  path_index_ = 0;
}

bool GridSocialStrategy::build_scenarios(const CellFrame& frame, std::span<const GridCell> path,
                                         std::uint32_t plan_id, const hal::Odometry& pose,
                                         std::span<const PeopleBelief::Hypothesis> drawn) {
  const GridCell robot = frame.cell_at(pose.x_m, pose.y_m);
  const auto distance = [&](std::size_t k) {
    return std::hypot(path[k].i - robot.i, path[k].j - robot.j);
  };
  // A new path (a plan, or an Avoid replan): find the robot on it again.
  if (plan_id != plan_id_) {
    plan_id_ = plan_id;
    path_index_ = 0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      if (distance(k) < distance(static_cast<std::size_t>(path_index_)))
        path_index_ = static_cast<int>(k);
    }
  }
  // Move the index on while the robot is nearer a later cell (the path only goes forward).
  for (std::size_t k = static_cast<std::size_t>(path_index_) + 1;
       k < path.size() && k < static_cast<std::size_t>(path_index_) + 8; ++k) {
    if (distance(k) <= distance(static_cast<std::size_t>(path_index_)))
      path_index_ = static_cast<int>(k);
  }
  const std::size_t ahead =
      std::min(path.size() - static_cast<std::size_t>(path_index_), SocialModel::kMaxPath);
  // In the goal's own cell the path is that one cell: the model ends there, and Go (the final
  // approach) is chosen unless someone is within reach.
  if (!model_->set_path(
          std::span<const GridCell>(&path[static_cast<std::size_t>(path_index_)], ahead))) {
    return false;
  }
  // The scenarios: draws from the belief, in the model's cells.
  const double cell = frame.cell_m;
  const double step_s = cell / std::max(0.05, config_.robot_speed_mps);
  const auto course = [&](double v) {
    return static_cast<std::int8_t>(std::clamp<long>(std::lround(v * step_s / cell), -3, 3));
  };
  // Below walking pace a hypothesis stands (the model then lets it shuffle at random): a track's
  // velocity spread round a person standing still is not a course.
  const double standing2 = kStandingSpeedMps * kStandingSpeedMps;
  for (std::uint32_t k = 0; k < config_.scenarios; ++k) {
    SocialModel::State& s = scenarios_[k];
    s = SocialModel::State{};
    s.index = 0;
    int m = 0;
    for (const PersonHypothesis& h : drawn[k]) {
      if (!h.present) continue;
      const GridCell c = frame.cell_at(h.x_m, h.y_m);
      const bool walking = h.vx_mps * h.vx_mps + h.vy_mps * h.vy_mps >= standing2;
      s.people[static_cast<std::size_t>(m++)] = {static_cast<std::int16_t>(c.i),
                                                 static_cast<std::int16_t>(c.j),
                                                 walking ? course(h.vx_mps) : std::int8_t{0},
                                                 walking ? course(h.vy_mps) : std::int8_t{0},
                                                 h.aware,
                                                 1};
    }
  }
  return true;
}

bool GridSocialStrategy::decide(const SearchBudget& budget, hal::Random& rng, SocialDecision& d) {
  const int a = search_action(
      *solver_, std::span<const SocialModel::State>(scenarios_.get(), config_.scenarios), budget,
      rng, d);
  if (a < 0) return false;
  d.action = a == SocialModel::kGo ? SocialAction::kGo : SocialAction::kWait;
  return true;
}

}  // namespace socnav::planner
