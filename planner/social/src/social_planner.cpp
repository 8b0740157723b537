#include "socnav/planner/social_planner.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/planner/passage.hpp"

namespace socnav::planner {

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
    case SocialAction::kGiveWay:
      return "give-way";
  }
  return "?";
}

hal::Status SocialPlanner::init(const SocialPlannerConfig& config) {
  config_ = config;
  despot::SolverConfig sc;
  sc.scenarios = config.scenarios;
  sc.search_depth = config.search_depth;
  sc.max_vnodes = sc.max_qnodes = config.max_vnodes;
  sc.max_tree_particles = config.max_tree_particles;
  sc.split_rollouts = config.split_rollouts;
  strategy_ = nullptr;
  if (config.continuous) {
    if (hal::Status ready = continuous_.init(config, sc); !ready) return ready;
    strategy_ = &continuous_;
  } else {
    if (hal::Status ready = grid_.init(config, sc); !ready) return ready;
    strategy_ = &grid_;
  }
  belief_ = std::make_unique<PeopleBelief>();
  if (hal::Status b = belief_->init(config.belief); !b) return b;
  drawn_ = std::make_unique<PeopleBelief::Hypothesis[]>(config.scenarios);
  reset();
  return hal::Status::success();
}

void SocialPlanner::reset() {
  map_ = nullptr;
  have_path_ = false;
  waiting_since_ns_ = -1;
  step_heading_ = -1;
  scenario_count_ = 0;
  belief_time_ns_ = -1;
  belief_stats_ = {};
  prepared_version_ = 0xFFFFFFFF;
  rng_.reseed(kSeed);
  if (strategy_ != nullptr) strategy_->reset();
  if (belief_ != nullptr) belief_->reset();
}

void SocialPlanner::build_belief(const CellFrame& frame, std::span<const GridCell> path,
                                 std::uint32_t plan_id, const hal::Odometry& pose,
                                 std::span<const PersonReport> people, hal::TimeNs world_now_ns) {
  scenario_count_ = 0;
  people_ = 0;
  have_path_ = false;
  if (strategy_ == nullptr || !(frame.cell_m > 0.0)) return;  // no map yet
  const GridCell robot = frame.cell_at(pose.x_m, pose.y_m);

  // The nearest tracked people in the window, nearest first.
  struct Near {
    const PersonReport* person;
    double d2;
  };
  std::array<Near, kMaxTrackedPeople> near{};
  std::size_t n = 0;
  for (const PersonReport& p : people) {
    if (n == near.size()) break;
    const GridCell c = frame.cell_at(p.x_m, p.y_m);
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
  belief_stats_ = belief_->update(std::span<const PersonReport>(reports_.data(), n), dt_s, rng_);

  base_ = {pose.x_m, pose.y_m, pose.yaw_rad, config_.robot_speed_mps};
  if (path.size() < 2) return;
  belief_->sample(std::span<PeopleBelief::Hypothesis>(drawn_.get(), config_.scenarios), rng_);
  have_path_ = strategy_->build_scenarios(
      frame, path, plan_id, pose,
      std::span<const PeopleBelief::Hypothesis>(drawn_.get(), config_.scenarios));
  scenario_count_ = have_path_ ? config_.scenarios : 0;
}

void SocialPlanner::prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                                 std::uint32_t path_version) {
  prepared_version_ = path_version;
  map_ = &map;
  if (strategy_ != nullptr) strategy_->prepare_path(smooth, map, path_version);
}

SocialDecision SocialPlanner::decide(const hal::Clock& clock, hal::TimeNs deadline_ns,
                                     hal::TimeNs world_now_ns, bool held,
                                     const despot::SearchCut* replay_cut) {
  SocialDecision d;
  d.people = people_;
  const int step_under_way = step_heading_;  // goes on only if this cycle takes it again
  step_heading_ = -1;
  if (!have_path_ || scenario_count_ == 0) {
    d.no_path = true;
    return d;  // Wait
  }
  if (!strategy_->decide({&clock, deadline_ns, config_.max_trials, replay_cut}, rng_, d)) {
    return d;  // no time: Wait
  }
  // A passage is no place to stand (passage.hpp): the model's Wait there is Go on through.
  if (d.action == SocialAction::kWait && config_.passage_width_m > 0.0 && map_ != nullptr &&
      in_passage(*map_, base_.x_m, base_.y_m, base_.heading_rad, config_.passage_width_m,
                 config_.passage_reach_m)) {
    d.action = SocialAction::kGo;
    d.passage_go = true;
  }
  // Going on, whatever the model chose, may not walk the base into a walker's way.
  if (d.action != SocialAction::kWait) {
    BaseMotion base = base_;
    base.speed_mps *= d.speed_scale;
    if (walker_guard_holds(base, std::span<const PersonReport>(reports_.data(), people_),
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
  // Standing, or going on, where an unaware walker would still come too near: step off their way.
  const bool plain = d.action == SocialAction::kWait || d.action == SocialAction::kGo ||
                     d.action == SocialAction::kSlow;
  if (plain && map_ != nullptr) {
    BaseMotion planned = base_;
    planned.speed_mps =
        d.action == SocialAction::kWait || held ? 0.0 : base_.speed_mps * d.speed_scale;
    const GiveWayStep step =
        plan_give_way(planned, std::span<const PersonReport>(reports_.data(), people_), *map_,
                      config_.walker_guard, config_.give_way, step_under_way);
    step_heading_ = step.heading;
    if (step.taken) {
      d.action = SocialAction::kGiveWay;
      d.give_way_vx_mps = step.vx_mps;
      d.give_way_vy_mps = step.vy_mps;
    }
  }
  return d;
}

}  // namespace socnav::planner
