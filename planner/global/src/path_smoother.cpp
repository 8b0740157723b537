#include "socnav/planner/path_smoother.hpp"

#include <cmath>
#include <span>

namespace socnav::planner {
namespace {

// Appends a sample; false when the path's capacity is exhausted.
bool append(SmoothPath& out, double x, double y, double heading) {
  PathPoint p{x, y, heading, 0.0};
  if (!out.points.empty()) {
    const PathPoint& last = out.points.back();
    p.s_m = last.s_m + std::hypot(x - last.x_m, y - last.y_m);
  }
  return out.points.try_push_back(p);
}

}  // namespace

hal::Status PathSmoother::smooth(const PlanningGrid& grid, const ObstacleMap& map,
                                 const GridPath& path, const SmoothingOptions& options,
                                 SmoothPath& out, const PathEnds* ends) {
  out.points.clear();
  out.length_m = 0.0;
  if (path.empty() || !(options.step_m > 0.0)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "smoothing: empty path or step %g m",
                            options.step_m);
  }
  knot_count_ = path.size();
  for (std::size_t k = 0; k < path.size(); ++k) {
    knot_x_[k] = grid.waypoint_x_m(path[k]);
    knot_y_[k] = grid.waypoint_y_m(path[k]);
  }
  if (ends != nullptr) {
    const std::size_t last = path.size() - 1;
    const std::size_t next = path.size() > 1 ? 1 : 0;
    const std::size_t before = path.size() > 1 ? last - 1 : 0;
    if (!map.blocked_at(ends->start_x_m, ends->start_y_m) &&
        map.segment_clear(ends->start_x_m, ends->start_y_m, knot_x_[next], knot_y_[next])) {
      knot_x_[0] = ends->start_x_m;
      knot_y_[0] = ends->start_y_m;
    }
    if (!map.blocked_at(ends->goal_x_m, ends->goal_y_m) &&
        map.segment_clear(knot_x_[before], knot_y_[before], ends->goal_x_m, ends->goal_y_m)) {
      knot_x_[last] = ends->goal_x_m;
      knot_y_[last] = ends->goal_y_m;
    }
    // Replacing both ends of a two-cell path can leave two knots in one place.
    if (path.size() > 1 && std::hypot(knot_x_[1] - knot_x_[0], knot_y_[1] - knot_y_[0]) < 1e-6) {
      knot_x_[1] = grid.waypoint_x_m(path[1]);
      knot_y_[1] = grid.waypoint_y_m(path[1]);
    }
  }
  if (path.size() == 1) {
    (void)append(out, knot_x_[0], knot_y_[0], 0.0);
    out.smoothing = Smoothing::kPolyline;
    return hal::Status::success();
  }

  out.smoothing = Smoothing::kSpline;
  for (std::uint32_t round = 0;; ++round) {
    const std::size_t blocked = sample_spline(map, options.step_m, out);
    if (blocked == kClear && !out.points.full()) break;
    if (blocked == kClear || round >= options.max_densify_rounds || knot_count_ + 2 > kMaxKnots) {
      sample_polyline(options.step_m, out);
      out.smoothing = Smoothing::kPolyline;
      break;
    }
    // Add the mid-points of the segments on either side of the blocked interval.
    const std::size_t first = blocked > 0 ? blocked - 1 : 0;
    const std::size_t last = blocked + 1 < knot_count_ - 1 ? blocked + 1 : knot_count_ - 2;
    std::size_t n = 0;
    for (std::size_t k = 0; k < knot_count_; ++k) {
      scratch_x_[n] = knot_x_[k];
      scratch_y_[n] = knot_y_[k];
      ++n;
      if (k >= first && k <= last && k + 1 < knot_count_ && n < kMaxKnots) {
        scratch_x_[n] = 0.5 * (knot_x_[k] + knot_x_[k + 1]);
        scratch_y_[n] = 0.5 * (knot_y_[k] + knot_y_[k + 1]);
        ++n;
      }
    }
    knot_count_ = n;
    for (std::size_t k = 0; k < n; ++k) {
      knot_x_[k] = scratch_x_[k];
      knot_y_[k] = scratch_y_[k];
    }
    out.smoothing = Smoothing::kDensifiedSpline;
  }
  if (out.points.full()) {
    return hal::Error::make(hal::ErrorCode::kCapacity,
                            "the smoothed path needs more than %zu points at %g m", kMaxPathPoints,
                            options.step_m);
  }
  out.length_m = out.points.back().s_m;
  return hal::Status::success();
}

std::size_t PathSmoother::sample_spline(const ObstacleMap& map, double step_m, SmoothPath& out) {
  out.points.clear();
  const std::size_t n = knot_count_;
  knot_t_[0] = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    knot_t_[k] =
        knot_t_[k - 1] + std::hypot(knot_x_[k] - knot_x_[k - 1], knot_y_[k] - knot_y_[k - 1]);
  }
  // Chord-length parameter: the derivative at the ends is the unit direction of the end segments.
  const double h0 = knot_t_[1] - knot_t_[0];
  const double h1 = knot_t_[n - 1] - knot_t_[n - 2];
  const std::span<const double> t(knot_t_.data(), n);
  (void)spline_x_.fit(t, {knot_x_.data(), n}, (knot_x_[1] - knot_x_[0]) / h0,
                      (knot_x_[n - 1] - knot_x_[n - 2]) / h1);
  (void)spline_y_.fit(t, {knot_y_.data(), n}, (knot_y_[1] - knot_y_[0]) / h0,
                      (knot_y_[n - 1] - knot_y_[n - 2]) / h1);
  const double total = knot_t_[n - 1];
  const auto samples = static_cast<std::size_t>(std::ceil(total / step_m));
  std::size_t hint_x = 0, hint_y = 0;
  for (std::size_t s = 0; s <= samples; ++s) {
    const double t_s = s == samples ? total : static_cast<double>(s) * step_m;
    double dx = 0.0, dy = 0.0;
    const double x = spline_x_.evaluate(t_s, hint_x, dx);
    const double y = spline_y_.evaluate(t_s, hint_y, dy);
    if (map.blocked_at(x, y)) return hint_x;
    if (!append(out, x, y, std::atan2(dy, dx))) return kClear;  // full: the caller reports it
  }
  return kClear;
}

void PathSmoother::sample_polyline(double step_m, SmoothPath& out) {
  out.points.clear();
  for (std::size_t k = 0; k + 1 < knot_count_; ++k) {
    const double dx = knot_x_[k + 1] - knot_x_[k];
    const double dy = knot_y_[k + 1] - knot_y_[k];
    const double length = std::hypot(dx, dy);
    const double heading = std::atan2(dy, dx);
    const auto steps = static_cast<std::size_t>(std::ceil(length / step_m));
    for (std::size_t s = 0; s < steps; ++s) {
      const double f = static_cast<double>(s) / static_cast<double>(steps);
      if (!append(out, knot_x_[k] + f * dx, knot_y_[k] + f * dy, heading)) return;
    }
  }
  const std::size_t last = knot_count_ - 1;
  (void)append(out, knot_x_[last], knot_y_[last],
               out.points.empty() ? 0.0 : out.points.back().heading_rad);
}

}  // namespace socnav::planner
