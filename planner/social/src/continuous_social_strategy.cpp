#include "socnav/planner/continuous_social_strategy.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::planner {
namespace {

// Kept between the base and a wall when it steps aside.
constexpr double kSideClearanceM = 0.05;

}  // namespace

hal::Status ContinuousSocialStrategy::init(const SocialPlannerConfig& config,
                                           const despot::SolverConfig& solver) {
  config_ = config;
  ContinuousModelConfig cm = config.continuous_model;
  cm.social = config.model;
  cm.speed_mps = config.robot_speed_mps;
  cm.grid_step_s = config.model.cell_m / std::max(0.05, config.robot_speed_mps);
  model_ = std::make_unique<ContinuousSocialModel>(cm);
  solver_ = std::make_unique<despot::Solver<ContinuousSocialModel>>();
  if (hal::Status ready = solver_->init(*model_, solver); !ready) return ready;
  scenarios_ = std::make_unique<ContinuousSocialModel::State[]>(config.scenarios);
  samples_ = std::make_unique<ContinuousSocialModel::PathSample[]>(kMaxSamples);
  reset();
  return hal::Status::success();
}

void ContinuousSocialStrategy::reset() {
  sample_count_ = sample_index_ = 0;
  samples_version_ = 0xFFFFFFFF;
  fresh_samples_ = false;
  offset_m_ = offset_target_m_ = 0.0;
}

void ContinuousSocialStrategy::prepare_path(const SmoothPath& smooth, const ObstacleMap& map,
                                            std::uint32_t path_version) {
  samples_version_ = path_version;
  sample_count_ = sample_index_ = 0;
  offset_target_m_ = 0.0;
  fresh_samples_ = true;
  if (smooth.points.empty()) return;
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

bool ContinuousSocialStrategy::build_scenarios(const CellFrame&, std::span<const GridCell>,
                                               std::uint32_t plan_id, const hal::Odometry& pose,
                                               std::span<const PeopleBelief::Hypothesis> drawn) {
  // Samples of another path than this one (the plan stage prepares them with the path): nothing
  // to plan on, so the decision is Wait.
  if (samples_version_ != plan_id || sample_count_ == 0) return false;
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
  if (!model_->set_path(std::span<const ContinuousSocialModel::PathSample>(
          &samples_[sample_index_], sample_count_ - sample_index_))) {
    return false;
  }
  const double d = std::clamp(offset_m_, -static_cast<double>(here.room_right_m),
                              static_cast<double>(here.room_left_m));
  for (std::uint32_t k = 0; k < config_.scenarios; ++k) {
    ContinuousSocialModel::State& s = scenarios_[k];
    s = ContinuousSocialModel::State{};
    s.d_m = static_cast<float>(d);
    int m = 0;
    for (const PersonHypothesis& h : drawn[k]) {
      if (!h.present) continue;
      s.people[static_cast<std::size_t>(m++)] = h;
    }
  }
  return true;
}

bool ContinuousSocialStrategy::decide(const SearchBudget& budget, hal::Random& rng,
                                      SocialDecision& d) {
  const int a = search_action(
      *solver_, std::span<const ContinuousSocialModel::State>(scenarios_.get(), config_.scenarios),
      budget, rng, d);
  if (a < 0) return false;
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
  return true;
}

}  // namespace socnav::planner
