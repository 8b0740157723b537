#include "socnav/firmware/social_planner.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::firmware {

const char* to_string(SocialAction action) {
  switch (action) {
    case SocialAction::kGo: return "go";
    case SocialAction::kWait: return "wait";
    case SocialAction::kAvoid: return "avoid";
  }
  return "?";
}

hal::Status SocialPlanner::init(const SocialPlannerConfig& config) {
  config_ = config;
  model_ = std::make_unique<planner::SocialModel>(config.model);
  solver_ = std::make_unique<planner::despot::Solver<planner::SocialModel>>();
  planner::despot::SolverConfig sc;
  sc.scenarios = config.scenarios;
  sc.search_depth = config.search_depth;
  sc.max_vnodes = sc.max_qnodes = config.max_vnodes;
  sc.max_tree_particles = config.max_tree_particles;
  hal::Status ready = solver_->init(*model_, sc);
  if (!ready) return ready;
  scenarios_ = std::make_unique<planner::SocialModel::State[]>(config.scenarios);
  reset();
  return hal::Status::success();
}

void SocialPlanner::reset() {
  plan_id_ = 0xFFFFFFFF;
  path_index_ = 0;
  have_path_ = false;
  waiting_since_ns_ = -1;
  scenario_count_ = 0;
}

void SocialPlanner::build_belief(const planner::PlanningGrid& grid, const planner::GridPath& path,
                                 std::uint32_t plan_id, const hal::Odometry& pose,
                                 std::span<const perception::Track> tracks,
                                 const perception::AwarenessIntegrator& awareness) {
  scenario_count_ = 0;
  people_ = 0;
  if (path.size() < 2 || model_ == nullptr) {
    have_path_ = false;
    return;
  }
  const planner::GridCell robot = grid.cell_at(pose.x_m, pose.y_m);
  const auto distance = [&](std::size_t k) {
    return std::hypot(path[k].i - robot.i, path[k].j - robot.j);
  };
  // A new path (a plan, or an Avoid replan): find the robot on it again.
  if (plan_id != plan_id_) {
    plan_id_ = plan_id;
    path_index_ = 0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      if (distance(k) < distance(static_cast<std::size_t>(path_index_))) path_index_ = static_cast<int>(k);
    }
  }
  // Move the index on while the robot is nearer a later cell (the path only goes forward).
  for (std::size_t k = static_cast<std::size_t>(path_index_) + 1; k < path.size() && k < static_cast<std::size_t>(path_index_) + 8; ++k) {
    if (distance(k) <= distance(static_cast<std::size_t>(path_index_))) path_index_ = static_cast<int>(k);
  }
  const std::size_t ahead = std::min(path.size() - static_cast<std::size_t>(path_index_), planner::SocialModel::kMaxPath);
  have_path_ = model_->set_path(std::span<const planner::GridCell>(&path[static_cast<std::size_t>(path_index_)], ahead)) &&
               ahead >= 2;
  if (!have_path_) return;

  // The nearest tracked people in the window, nearest first.
  struct Near {
    const perception::Track* track;
    double d2;
  };
  std::array<Near, perception::PersonTracker::kMaxTracks> near{};
  std::size_t n = 0;
  for (const perception::Track& t : tracks) {
    if (!t.confirmed) continue;
    const planner::GridCell c = grid.cell_at(t.state(0), t.state(1));
    if (std::abs(c.i - robot.i) > planner::SocialModel::kWindowHalf ||
        std::abs(c.j - robot.j) > planner::SocialModel::kWindowHalf) {
      continue;
    }
    const double dx = t.state(0) - pose.x_m, dy = t.state(1) - pose.y_m;
    near[n++] = {&t, dx * dx + dy * dy};
  }
  std::sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n),
            [](const Near& a, const Near& b) { return a.d2 < b.d2; });
  n = std::min<std::size_t>(n, planner::SocialModel::kMaxPeople);
  people_ = static_cast<std::uint32_t>(n);

  const double cell = grid.resolution_m();
  const double step_s = cell / std::max(0.05, config_.robot_speed_mps);
  const double reliable = 1.0 - config_.model.awareness_error;
  for (std::uint32_t k = 0; k < config_.scenarios; ++k) {
    planner::SocialModel::State& s = scenarios_[k];
    s = planner::SocialModel::State{};
    s.index = 0;
    for (std::size_t p = 0; p < n; ++p) {
      const perception::Track& t = *near[p].track;
      // A draw from the track's position estimate.
      const double sx = std::sqrt(std::max(0.0, t.covariance(0, 0)));
      const double sy = std::sqrt(std::max(0.0, t.covariance(1, 1)));
      const planner::GridCell c = grid.cell_at(t.state(0) + sx * rng_.normal(), t.state(1) + sy * rng_.normal());
      const auto course = [&](double v) {
        return static_cast<std::int8_t>(std::clamp<long>(std::lround(v * step_s / cell), -3, 3));
      };
      const bool g_aware = awareness.awareness(t.id) == 1;
      const bool aware = (rng_.uniform() < reliable) == g_aware;
      s.people[p] = {static_cast<std::int16_t>(c.i), static_cast<std::int16_t>(c.j), course(t.state(2)),
                     course(t.state(3)), static_cast<std::uint8_t>(aware), 1};
    }
  }
  scenario_count_ = config_.scenarios;
}

SocialDecision SocialPlanner::decide(const hal::Clock& clock, hal::TimeNs deadline_ns, hal::TimeNs world_now_ns,
                                     bool held) {
  SocialDecision d;
  d.people = people_;
  if (!have_path_ || scenario_count_ == 0) {
    d.no_path = true;
    return d;  // Wait
  }
  planner::despot::SearchLimits limits;
  if (config_.max_trials > 0) {
    // A fixed number of trials and no clock: the same decisions on any machine (tests and
    // repeatable simulation; the executive's deadline still guards the cycle).
    limits.max_trials = config_.max_trials;
  } else {
    limits.clock = &clock;
    limits.deadline_ns = deadline_ns;
  }
  planner::despot::SearchStats stats;
  const auto chosen = solver_->search(std::span<const planner::SocialModel::State>(scenarios_.get(), scenario_count_),
                                      rng_.next_u64(), limits, stats);
  d.trials = stats.trials;
  d.deadline_reached = stats.deadline_reached;
  if (stats.trials == 0 && limits.clock != nullptr && clock.now_ns() >= deadline_ns) return d;  // no time: Wait
  d.action = chosen.action == planner::SocialModel::kGo ? SocialAction::kGo : SocialAction::kWait;
  // Blocked: Wait chosen (or Go held by the protective field) without a break for the block time.
  if (d.action == SocialAction::kWait || held) {
    if (waiting_since_ns_ < 0) waiting_since_ns_ = world_now_ns;
    if (hal::ns_to_s(world_now_ns - waiting_since_ns_) >= config_.block_time_s) {
      d.action = SocialAction::kAvoid;
      waiting_since_ns_ = -1;
    }
  } else {
    waiting_since_ns_ = -1;
  }
  return d;
}

}  // namespace socnav::firmware
