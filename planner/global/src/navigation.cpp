#include "socnav/planner/navigation.hpp"

#include <algorithm>
#include <cmath>

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::planner {

const char* to_string(NavigationState state) {
  switch (state) {
    case NavigationState::kNoMap:
      return "no-map";
    case NavigationState::kIdle:
      return "idle";
    case NavigationState::kPlanPending:
      return "plan-pending";
    case NavigationState::kFollowing:
      return "following";
    case NavigationState::kArrived:
      return "arrived";
    case NavigationState::kFailed:
      return "failed";
    case NavigationState::kCancelled:
      return "cancelled";
  }
  return "?";
}

GoalState goal_state(NavigationState state) {
  switch (state) {
    case NavigationState::kNoMap:
    case NavigationState::kIdle:
      return GoalState::kNone;
    case NavigationState::kPlanPending:
    case NavigationState::kFollowing:
      return GoalState::kActive;
    case NavigationState::kArrived:
      return GoalState::kReached;
    case NavigationState::kFailed:
      return GoalState::kUnreachable;
    case NavigationState::kCancelled:
      return GoalState::kCancelled;
  }
  return GoalState::kNone;
}

const char* to_string(GoalState state) {
  switch (state) {
    case GoalState::kNone:
      return "none";
    case GoalState::kActive:
      return "active";
    case GoalState::kReached:
      return "reached";
    case GoalState::kUnreachable:
      return "unreachable";
    case GoalState::kCancelled:
      return "cancelled";
  }
  return "?";
}

hal::Result<LoadedMap> Navigation::load_map_file(const char* yaml_path) {
  state_ = NavigationState::kNoMap;
  const hal::alloc::Scope heap;
  auto loaded = load_map(yaml_path, options_.map, map_, grid_);
  map_heap_bytes_ = heap.bytes();
  if (loaded) {
    regions_.label(grid_);
    free_space_.label(map_);
    state_ = NavigationState::kIdle;
    ++map_version_;
  }
  return loaded;
}

hal::Status Navigation::set_map(std::uint32_t width, std::uint32_t height, double resolution_m,
                                double origin_x_m, double origin_y_m,
                                std::span<const std::uint8_t> states) {
  state_ = NavigationState::kNoMap;
  hal::Status assigned = map_.assign(width, height, resolution_m, origin_x_m, origin_y_m, states);
  if (!assigned) return assigned;
  map_.inflate(options_.map.robot_radius_m, options_.map.speck_max_pixels);
  hal::Status built = grid_.build(map_, options_.map.planning_resolution_m);
  if (!built) return built;
  regions_.label(grid_);
  free_space_.label(map_);
  state_ = NavigationState::kIdle;
  ++map_version_;
  return hal::Status::success();
}

hal::Status Navigation::check_goal(double x_m, double y_m, double robot_x_m,
                                   double robot_y_m) const {
  if (hal::Status on_map = check_free(x_m, y_m); !on_map) return on_map;
  const std::uint32_t goal_region = regions_.region(grid_.cell_at(x_m, y_m));
  // The robot's region: its own cell's, or (standing clear in a cell the grid calls an obstacle,
  // as on a grid given cell by cell) that of any neighbour it can drive to in a straight line.
  const GridCell robot = grid_.cell_at(robot_x_m, robot_y_m);
  if (regions_.region(robot) == goal_region) return hal::Status::success();
  for (const Move& m : kMoves) {
    const GridCell n{robot.i + m.di, robot.j + m.dj};
    if (regions_.region(n) == goal_region &&
        map_.segment_clear(robot_x_m, robot_y_m, grid_.waypoint_x_m(n), grid_.waypoint_y_m(n))) {
      return hal::Status::success();
    }
  }
  return unreachable(x_m, y_m, robot_x_m, robot_y_m);
}

hal::Error Navigation::unreachable(double x_m, double y_m, double robot_x_m,
                                   double robot_y_m) const {
  return hal::Error::make(
      hal::ErrorCode::kInvalidArgument,
      "the goal (%.2f, %.2f) m cannot be reached from the robot at (%.2f, %.2f) m: %s", x_m, y_m,
      robot_x_m, robot_y_m, to_string(free_space_.separation(robot_x_m, robot_y_m, x_m, y_m)));
}

void Navigation::cancel() {
  if (state_ == NavigationState::kNoMap) return;
  state_ = NavigationState::kCancelled;
  follower_.reset();
}

hal::Status Navigation::check_free(double x_m, double y_m) const {
  if (state_ == NavigationState::kNoMap) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "a goal needs a map first");
  }
  const GridCell goal = grid_.cell_at(x_m, y_m);
  if (!grid_.contains(goal)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the goal (%.2f, %.2f) m is outside the map", x_m, y_m);
  }
  if (grid_.occupancy(goal) == CellOccupancy::kObstacle || map_.blocked_at(x_m, y_m)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the goal (%.2f, %.2f) m is in an obstacle (or closer to one than "
                            "the robot's radius)",
                            x_m, y_m);
  }
  return hal::Status::success();
}

hal::Status Navigation::set_goal(double x_m, double y_m) {
  if (hal::Status on_map = check_free(x_m, y_m); !on_map) return on_map;
  goal_x_m_ = x_m;
  goal_y_m_ = y_m;
  state_ = NavigationState::kPlanPending;
  return hal::Status::success();
}

hal::Status Navigation::plan(double x_m, double y_m) {
  if (state_ == NavigationState::kNoMap || state_ == NavigationState::kIdle ||
      state_ == NavigationState::kCancelled) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "no goal to plan for");
  }
  ++plans_;
  state_ = NavigationState::kFailed;
  const GridCell start = grid_.cell_at(x_m, y_m);
  if (!grid_.contains(start)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "the robot at (%.2f, %.2f) m is outside the map", x_m, y_m);
  }
  hal::Status solved = mdp_.solve(grid_, grid_.cell_at(goal_x_m_, goal_y_m_), options_.mdp);
  if (!solved) return solved;
  const GridCell from = start_cell(start, x_m, y_m);
  hal::Status extracted = extract_path(mdp_, grid_, from, grid_path_);
  if (!extracted) {
    // Apart on the static grid: say why in the map's terms (else people are in the way).
    const bool apart =
        regions_.region(from) != regions_.region(grid_.cell_at(goal_x_m_, goal_y_m_));
    if (extracted.error().code == hal::ErrorCode::kNotFound && apart) {
      return unreachable(goal_x_m_, goal_y_m_, x_m, y_m);
    }
    return extracted;
  }
  return smooth_and_follow(x_m, y_m);
}

hal::Status Navigation::smooth_and_follow(double x_m, double y_m) {
  ++path_version_;
  const PathEnds ends{x_m, y_m, goal_x_m_, goal_y_m_};
  hal::Status smoothed =
      smoother_.smooth(grid_, map_, grid_path_, options_.smoothing, path_, &ends);
  if (!smoothed) {
    state_ = NavigationState::kFailed;
    return smoothed;
  }
  if (hal::Status resampled = resample_path(grid_, grid_path_, social_frame(), social_path_);
      !resampled) {
    state_ = NavigationState::kFailed;
    return resampled;
  }
  follower_.reset();
  state_ = NavigationState::kFollowing;
  return hal::Status::success();
}

CellFrame Navigation::social_frame() const {
  if (state_ == NavigationState::kNoMap) return {0.0, 0.0, 0.0};
  CellFrame frame = grid_.frame();
  if (options_.social_cell_m > 0.0) frame.cell_m = options_.social_cell_m;
  return frame;
}

std::int32_t Navigation::replan_window_side() const {
  const double side_m = options_.replan_window_cells * social_frame().cell_m;
  const auto cells = static_cast<std::int32_t>(std::ceil(side_m / grid_.resolution_m() - 1e-9));
  return std::clamp(cells, std::int32_t{3}, LocalReplanner::kMaxWindowSide);
}

hal::Status Navigation::avoid(std::span<const PersonPosition> people, double x_m, double y_m) {
  if (state_ != NavigationState::kFollowing) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "no goal to replan for");
  }
  grid_.clear_people();
  for (const PersonPosition& p : people) {
    // A full layer (thousands of cells) leaves the remaining people unmarked: counted, so the
    // caller can report it, and the replan goes on with the people it has.
    if (!grid_.mark_person(p.x_m, p.y_m,
                           p.radius_m > 0.0 ? p.radius_m : options_.person_radius_m)) {
      ++person_layer_overflows_;
      break;
    }
  }
  // The local window, when the robot is on its path.
  const GridCell robot = grid_.cell_at(x_m, y_m);
  last_avoid_local_ = false;
  for (std::size_t k = 0; k < grid_path_.size(); ++k) {
    if (grid_path_[k] != robot) continue;
    if (local_.replan(grid_, grid_path_, k, replan_window_side(), replanned_)) {
      grid_path_ = replanned_;
      last_avoid_local_ = true;
      return smooth_and_follow(x_m, y_m);
    }
    break;
  }
  ++plans_;
  // No way round (people fill a corridor): the robot keeps its path and waits; the executive
  // tries again after the next block time, when the people may have moved on.
  hal::Status solved = mdp_.solve(grid_, grid_.cell_at(goal_x_m_, goal_y_m_), options_.mdp);
  if (solved) solved = extract_path(mdp_, grid_, start_cell(robot, x_m, y_m), replanned_);
  if (!solved) {
    grid_.clear_people();
    return solved;
  }
  grid_path_ = replanned_;
  return smooth_and_follow(x_m, y_m);
}

GridCell Navigation::start_cell(GridCell cell, double x_m, double y_m) const {
  // A robot standing clear of obstacles in a cell the grid calls an obstacle (a grid given cell by
  // cell; on one resampled from a map such a cell has a clear pixel, so is free) starts from the
  // best neighbour it can drive to in a straight line.
  if (grid_.occupancy(cell) != CellOccupancy::kObstacle || map_.blocked_at(x_m, y_m)) {
    return cell;
  }
  GridCell best = cell;
  double best_cost = MdpPlanner::kUnreachable;
  for (const Move& m : kMoves) {
    const GridCell n{cell.i + m.di, cell.j + m.dj};
    if (!grid_.free(n) || !mdp_.reachable(n)) continue;
    const double cx = grid_.waypoint_x_m(n), cy = grid_.waypoint_y_m(n);
    const double cost = mdp_.value(n) + std::hypot(cx - x_m, cy - y_m) / grid_.resolution_m();
    if (cost < best_cost && map_.segment_clear(x_m, y_m, cx, cy)) {
      best_cost = cost;
      best = n;
    }
  }
  return best;
}

FollowerCommand Navigation::follow(double x_m, double y_m, double yaw_rad,
                                   const FollowerTarget& target) {
  if (state_ != NavigationState::kFollowing) return {};
  const FollowerCommand cmd =
      follower_.follow(path_, map_, x_m, y_m, yaw_rad, options_.follower, target);
  if (cmd.arrived) state_ = NavigationState::kArrived;
  return cmd;
}

}  // namespace socnav::planner
