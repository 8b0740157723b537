#include "socnav/planner/social_planner.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {
namespace {

// Slower than this, a person is standing (people walk at 0.4 m/s and more).
constexpr double kStandingSpeedMps = 0.2;
// Kept between the base and a wall when it steps aside.
constexpr double kSideClearanceM = 0.05;

}  // namespace

const char* to_string(SocialAction action) {
  switch (action) {
    case SocialAction::kGo:
      return "go";
    case SocialAction::kWait:
      return "wait";
    case SocialAction::kAvoid:
      return "avoid";
    case SocialAction::kSlow:
      return "slow";
    case SocialAction::kSideLeft:
      return "side-left";
    case SocialAction::kSideRight:
      return "side-right";
  }
  return "?";
}

hal::Status SocialPlanner::init(const SocialPlannerConfig& config) {
  config_ = config;
  model_ = std::make_unique<SocialModel>(config.model);
  solver_ = std::make_unique<despot::Solver<SocialModel>>();
  despot::SolverConfig sc;
  sc.scenarios = config.scenarios;
  sc.search_depth = config.search_depth;
  sc.max_vnodes = sc.max_qnodes = config.max_vnodes;
  sc.max_tree_particles = config.max_tree_particles;
  sc.split_rollouts = config.split_rollouts;
  hal::Status ready = solver_->init(*model_, sc);
  if (!ready) return ready;
  if (config.continuous) {
    ContinuousModelConfig cm = config.continuous_model;
    cm.social = config.model;
    cm.speed_mps = config.robot_speed_mps;
    cm.grid_step_s = config.model.cell_m / std::max(0.05, config.robot_speed_mps);
    cmodel_ = std::make_unique<ContinuousSocialModel>(cm);
    csolver_ = std::make_unique<despot::Solver<ContinuousSocialModel>>();
    if (hal::Status c = csolver_->init(*cmodel_, sc); !c) return c;
    cscenarios_ = std::make_unique<ContinuousSocialModel::State[]>(config.scenarios);
    samples_ = std::make_unique<ContinuousSocialModel::PathSample[]>(kMaxSamples);
  }
  scenarios_ = std::make_unique<SocialModel::State[]>(config.scenarios);
  belief_ = std::make_unique<PeopleBelief>();
  if (hal::Status b = belief_->init(config.belief); !b) return b;
  drawn_ = std::make_unique<PeopleBelief::Hypothesis[]>(config.scenarios);
  reset();
  return hal::Status::success();
}

void SocialPlanner::reset() {
  plan_id_ = 0xFFFFFFFF;
  path_index_ = 0;
  have_path_ = false;
  waiting_since_ns_ = -1;
  scenario_count_ = 0;
  belief_time_ns_ = -1;
  belief_stats_ = {};
  sample_count_ = sample_index_ = 0;
  samples_version_ = 0xFFFFFFFF;
  fresh_samples_ = false;
  offset_m_ = offset_target_m_ = 0.0;
  if (belief_ != nullptr) belief_->reset();
}

void SocialPlanner::build_belief(const PlanningGrid& grid, std::span<const GridCell> path,
                                 std::uint32_t plan_id, const hal::Odometry& pose,
                                 std::span<const PersonReport> people,
                                 hal::TimeNs world_now_ns) {
  scenario_count_ = 0;
  people_ = 0;
  have_path_ = false;
  if (model_ == nullptr || grid.cell_count() == 0) return;
  const GridCell robot = grid.cell_at(pose.x_m, pose.y_m);

  // The nearest tracked people in the window, nearest first.
  struct Near {
    const PersonReport* person;
    double d2;
  };
  std::array<Near, kMaxTrackedPeople> near{};
  std::size_t n = 0;
  for (const PersonReport& p : people) {
    if (n == near.size()) break;
    const GridCell c = grid.cell_at(p.x_m, p.y_m);
    if (std::abs(c.i - robot.i) > SocialModel::kWindowHalf ||
        std::abs(c.j - robot.j) > SocialModel::kWindowHalf) {
      continue;
    }
    const double dx = p.x_m - pose.x_m, dy = p.y_m - pose.y_m;
    near[n++] = {&p, dx * dx + dy * dy};
  }
  std::sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n),
            [](const Near& a, const Near& b) { return a.d2 < b.d2; });
  n = std::min<std::size_t>(n, SocialModel::kMaxPeople);
  people_ = static_cast<std::uint32_t>(n);

  // Correct the belief with this cycle's reports (kept for the walker guard in `decide`).
  for (std::size_t p = 0; p < n; ++p) reports_[p] = *near[p].person;
  const double dt_s = belief_time_ns_ < 0 ? 0.0 : hal::ns_to_s(world_now_ns - belief_time_ns_);
  belief_time_ns_ = world_now_ns;
  belief_stats_ =
      belief_->update(std::span<const PersonReport>(reports_.data(), n), dt_s, rng_);

  base_ = {pose.x_m, pose.y_m, pose.yaw_rad, config_.robot_speed_mps};
  if (path.size() < 2) return;
  const bool new_path = plan_id != plan_id_;
  belief_->sample(std::span<PeopleBelief::Hypothesis>(drawn_.get(), config_.scenarios),
                  rng_);
  if (config_.continuous) {
    plan_id_ = plan_id;
    build_continuous_scenarios(plan_id, pose);
  } else {
    const auto distance = [&](std::size_t k) {
      return std::hypot(path[k].i - robot.i, path[k].j - robot.j);
    };
    // A new path (a plan, or an Avoid replan): find the robot on it again.
    if (new_path) {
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
    const std::size_t ahead = std::min(path.size() - static_cast<std::size_t>(path_index_),
                                       SocialModel::kMaxPath);
    // In the goal's own cell the path is that one cell: the model ends there, and Go (the final
    // approach) is chosen unless someone is within reach.
    have_path_ = model_->set_path(
        std::span<const GridCell>(&path[static_cast<std::size_t>(path_index_)], ahead));
    if (!have_path_) return;
    build_grid_scenarios(grid);
  }
  scenario_count_ = have_path_ ? config_.scenarios : 0;
}

void SocialPlanner::build_grid_scenarios(const PlanningGrid& grid) {
  // The scenarios: draws from the belief, in the model's cells.
  const double cell = grid.resolution_m();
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
    for (const PersonHypothesis& h : drawn_[k]) {
      if (!h.present) continue;
      const GridCell c = grid.cell_at(h.x_m, h.y_m);
      const bool walking = h.vx_mps * h.vx_mps + h.vy_mps * h.vy_mps >= standing2;
      s.people[static_cast<std::size_t>(m++)] = {static_cast<std::int16_t>(c.i),
                                                 static_cast<std::int16_t>(c.j),
                                                 walking ? course(h.vx_mps) : std::int8_t{0},
                                                 walking ? course(h.vy_mps) : std::int8_t{0},
                                                 h.aware,
                                                 1};
    }
  }
}

void SocialPlanner::prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                                 std::uint32_t path_version) {
  samples_version_ = path_version;
  sample_count_ = sample_index_ = 0;
  offset_target_m_ = 0.0;
  fresh_samples_ = true;
  if (!config_.continuous || smooth.points.empty()) return;
  const auto& pts = smooth.points;
  // The path every kSampleSpacingM, with the room the map leaves on either side for the base
  // (checked against the map's obstacles at the base's radius: a coarse map's inflation may be
  // less than that).
  const double total = pts.back().s_m;
  sample_count_ = std::min<std::size_t>(
      kMaxSamples, static_cast<std::size_t>(total / ContinuousSocialModel::kSampleSpacingM) + 1);
  std::size_t k = 0;
  const double max_offset = config_.continuous_model.max_offset_m;
  const double clearance = config_.robot_radius_m + kSideClearanceM;
  for (std::size_t n = 0; n < sample_count_; ++n) {
    const double s_m =
        std::min(total, static_cast<double>(n) * ContinuousSocialModel::kSampleSpacingM);
    while (k + 1 < pts.size() && pts[k + 1].s_m <= s_m) ++k;
    const PathPoint& p = pts[k];
    ContinuousSocialModel::PathSample& out = samples_[n];
    out.x_m = static_cast<float>(p.x_m);
    out.y_m = static_cast<float>(p.y_m);
    out.heading_rad = static_cast<float>(p.heading_rad);
    const auto room = [&](double side) {
      double free = 0.0;
      for (double r = 0.05; r <= max_offset + 1e-9; r += 0.05) {
        if (map.obstacle_near(p.x_m - side * r * std::sin(p.heading_rad),
                              p.y_m + side * r * std::cos(p.heading_rad), clearance)) {
          break;
        }
        free = r;
      }
      return static_cast<float>(free);
    };
    out.room_left_m = room(1.0);
    out.room_right_m = room(-1.0);
  }
  if (sample_count_ > 0) {  // the last sample is the goal itself
    samples_[sample_count_ - 1].x_m = static_cast<float>(pts.back().x_m);
    samples_[sample_count_ - 1].y_m = static_cast<float>(pts.back().y_m);
  }
}

void SocialPlanner::build_continuous_scenarios(std::uint32_t plan_id, const hal::Odometry& pose) {
  // Samples of another path than this one (the plan stage prepares them with the path): nothing
  // to plan on, so the decision is Wait.
  if (samples_version_ != plan_id || sample_count_ == 0) return;
  // The robot's place on the path: the nearest sample a little ahead of the last (forward only),
  // and its signed offset to the left.
  const auto gap = [&](std::size_t n) {
    return std::hypot(samples_[n].x_m - pose.x_m, samples_[n].y_m - pose.y_m);
  };
  const std::size_t window = fresh_samples_ ? sample_count_ : 40;
  fresh_samples_ = false;
  for (std::size_t n = sample_index_ + 1; n < sample_count_ && n < sample_index_ + window; ++n) {
    if (gap(n) < gap(sample_index_)) sample_index_ = n;
  }
  const ContinuousSocialModel::PathSample& here = samples_[sample_index_];
  offset_m_ = -std::sin(here.heading_rad) * (pose.x_m - here.x_m) +
              std::cos(here.heading_rad) * (pose.y_m - here.y_m);
  have_path_ = cmodel_->set_path(std::span<const ContinuousSocialModel::PathSample>(
      &samples_[sample_index_], sample_count_ - sample_index_));
  if (!have_path_) return;
  const double d = std::clamp(offset_m_, -static_cast<double>(here.room_right_m),
                              static_cast<double>(here.room_left_m));
  for (std::uint32_t k = 0; k < config_.scenarios; ++k) {
    ContinuousSocialModel::State& s = cscenarios_[k];
    s = ContinuousSocialModel::State{};
    s.d_m = static_cast<float>(d);
    int m = 0;
    for (const PersonHypothesis& h : drawn_[k]) {
      if (!h.present) continue;
      s.people[static_cast<std::size_t>(m++)] = h;
    }
  }
}

template <typename Model>
int SocialPlanner::search(despot::Solver<Model>& solver,
                          std::span<const typename Model::State> scenarios, const hal::Clock& clock,
                          hal::TimeNs deadline_ns, SocialDecision& d) {
  despot::SearchLimits limits;
  if (config_.max_trials > 0) {
    // A fixed number of trials and no clock: the same decisions on any machine (tests and
    // repeatable simulation; the executive's deadline still guards the cycle).
    limits.max_trials = config_.max_trials;
  } else {
    limits.clock = &clock;
    limits.deadline_ns = deadline_ns;
  }
  despot::SearchStats stats;
  const auto chosen = solver.search(scenarios, rng_.next_u64(), limits, stats);
  d.trials = stats.trials;
  d.deadline_reached = stats.deadline_reached;
  if (stats.trials == 0 && limits.clock != nullptr && clock.now_ns() >= deadline_ns)
    return -1;  // no time
  return chosen.action;
}

SocialDecision SocialPlanner::decide(const hal::Clock& clock, hal::TimeNs deadline_ns,
                                     hal::TimeNs world_now_ns, bool held) {
  SocialDecision d;
  d.people = people_;
  if (!have_path_ || scenario_count_ == 0) {
    d.no_path = true;
    return d;  // Wait
  }
  if (config_.continuous) {
    const int a =
        search(*csolver_,
               std::span<const ContinuousSocialModel::State>(cscenarios_.get(), scenario_count_),
               clock, deadline_ns, d);
    if (a < 0) return d;  // no time: Wait
    const ContinuousSocialModel::PathSample& here = samples_[sample_index_];
    const double side = config_.continuous_model.side_step_m;
    const double left = std::min<double>(here.room_left_m, config_.continuous_model.max_offset_m);
    const double right = std::min<double>(here.room_right_m, config_.continuous_model.max_offset_m);
    switch (a) {
      case ContinuousSocialModel::kGo:
        d.action = SocialAction::kGo;
        break;
      case ContinuousSocialModel::kSlow:
        d.action = SocialAction::kSlow;
        d.speed_scale = 0.5;
        break;
      case ContinuousSocialModel::kSideLeft:
        d.action = SocialAction::kSideLeft;
        d.speed_scale = 0.5;
        offset_target_m_ = std::clamp(offset_m_ + side, -right, left);
        break;
      case ContinuousSocialModel::kSideRight:
        d.action = SocialAction::kSideRight;
        d.speed_scale = 0.5;
        offset_target_m_ = std::clamp(offset_m_ - side, -right, left);
        break;
      default:
        d.action = SocialAction::kWait;
        break;
    }
    d.lateral_offset_m = offset_target_m_;
  } else {
    const int a = search(
        *solver_, std::span<const SocialModel::State>(scenarios_.get(), scenario_count_),
        clock, deadline_ns, d);
    if (a < 0) return d;  // no time: Wait
    d.action = a == SocialModel::kGo ? SocialAction::kGo : SocialAction::kWait;
  }
  // Going on, whatever the model chose, may not walk the base into a walker's way.
  if (d.action != SocialAction::kWait) {
    BaseMotion base = base_;
    base.speed_mps *= d.speed_scale;
    if (walker_guard_holds(
            base, std::span<const PersonReport>(reports_.data(), people_),
            config_.walker_guard)) {
      d.action = SocialAction::kWait;
      d.walker_guard_held = true;
    }
  }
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

}  // namespace socnav::planner
