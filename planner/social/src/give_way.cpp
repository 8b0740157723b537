#include "socnav/planner/give_way.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace socnav::planner {
namespace {

// Samples of the time looked at: a walker at 1.3 m/s moves 0.26 m between samples.
constexpr int kSamplesPerHorizon = 15;
// Steps are judged over twice the horizon: a step back only puts the meeting off, and within the
// horizon alone it would look as good as a step aside.
constexpr int kJudgedHorizons = 2;

// The first part of a step, not checked against the walls.
constexpr double kLeaveM = 0.1;
// The shortest step worth taking, and how much shorter each try at a blocked step is.
constexpr double kShortestStepM = 0.15;
constexpr double kStepShorteningM = 0.05;

struct Motion {
  double x_m, y_m;
  double vx_mps, vy_mps;
  double stop_s;  // it stands from then on
};

bool walking(const PersonReport& p, const WalkerGuardConfig& guard) {
  return p.vx_mps * p.vx_mps + p.vy_mps * p.vy_mps >= guard.walking_mps * guard.walking_mps;
}

// The least distance over `horizons` times the horizon from the base moving as `base` says to
// any of `people` going on at their tracked velocities; `unaware_walkers_only` counts only those
// who threaten.
double least_gap(const Motion& base, std::span<const PersonReport> people,
                 const WalkerGuardConfig& guard, int horizons, bool unaware_walkers_only) {
  double least = std::numeric_limits<double>::infinity();
  const int samples = horizons * kSamplesPerHorizon;
  for (int k = 0; k <= samples; ++k) {
    const double t = guard.horizon_s * k / kSamplesPerHorizon;
    const double moved = std::min(t, base.stop_s);
    const double bx = base.x_m + moved * base.vx_mps, by = base.y_m + moved * base.vy_mps;
    for (const PersonReport& p : people) {
      if (unaware_walkers_only && (p.aware || !walking(p, guard))) continue;
      least = std::min(least, std::hypot(p.x_m + t * p.vx_mps - bx, p.y_m + t * p.vy_mps - by));
    }
  }
  return least;
}

// How far the base may step from (x, y) along the unit heading (c, s): the longest of `longest_m`
// and shorter lengths down to kShortestStepM that keeps `wall_clearance_m` of the map, measured
// from a little way out, so that a base already near a wall may step away from it, not along it;
// 0 if none does. A step that had to be whole was no step at all beside a wall: above the paper
// map's wall, 0.2 m from being as far off a walker's line as the corridor allows, the base had no
// step down and drove on into a walker 0.43 m aside (paper run 64).
double clear_reach(const ObstacleMap& map, double x_m, double y_m, double c, double s,
                   double longest_m, const GiveWayConfig& config) {
  // Counted, not summed: 0.6 less nine 0.05s must still reach the shortest step.
  for (int k = 0; longest_m - k * kStepShorteningM >= kShortestStepM - 1e-9; ++k) {
    const double reach = longest_m - k * kStepShorteningM;
    if (map.segment_keeps_clear(x_m + kLeaveM * c, y_m + kLeaveM * s, x_m + reach * c,
                                y_m + reach * s, config.wall_clearance_m)) {
      return reach;
    }
  }
  return 0.0;
}

}  // namespace

GiveWayStep plan_give_way(const BaseMotion& planned, std::span<const PersonReport> people,
                          const ObstacleMap& map, const WalkerGuardConfig& guard,
                          const GiveWayConfig& config, int under_way) {
  GiveWayStep step;
  if (!config.enabled || config.speed_mps <= 0.0) return step;
  const Motion as_planned{
      planned.x_m, planned.y_m, planned.speed_mps * std::cos(planned.heading_rad),
      planned.speed_mps * std::sin(planned.heading_rad), kJudgedHorizons * guard.horizon_s};
  if (least_gap(as_planned, people, guard, 1, true) >= guard.clearance_m) return step;
  const double planned_gap = least_gap(as_planned, people, guard, kJudgedHorizons, false);
  step.planned_gap_m = planned_gap;
  double best = -std::numeric_limits<double>::infinity();
  const double longest =
      std::min(config.max_step_m, config.speed_mps * kJudgedHorizons * guard.horizon_s);
  for (int h = 0; h < kGiveWayHeadings; ++h) {
    const double a = 2.0 * std::numbers::pi * h / kGiveWayHeadings;
    const double c = std::cos(a), s = std::sin(a);
    const double reach = clear_reach(map, planned.x_m, planned.y_m, c, s, longest, config);
    if (reach <= 0.0) continue;
    const Motion stepping{planned.x_m, planned.y_m, config.speed_mps * c, config.speed_mps * s,
                          reach / config.speed_mps};
    const double gap = least_gap(stepping, people, guard, kJudgedHorizons, false);
    const double needed = h == under_way ? planned_gap : planned_gap + config.min_gain_m;
    if (gap <= std::max(best, needed)) continue;
    best = gap;
    step = {true, h, stepping.vx_mps, stepping.vy_mps, planned_gap, gap};
  }
  return step;
}

}  // namespace socnav::planner
