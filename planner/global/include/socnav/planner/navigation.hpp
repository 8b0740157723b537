#pragma once
// The navigation state of the firmware: the map (inflated and resampled to the planning grid),
// the goal, the MDP policy towards it, the grid path and the smoothed path, and the follower on
// it. All storage is static (tens of megabytes: the grids hold a million cells); loading a map is
// initialisation, planning and following run in the loop without the heap.
#include <cstdint>
#include <span>

#include "socnav/hal/result.hpp"
#include "socnav/planner/free_space_regions.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/grid_regions.hpp"
#include "socnav/planner/local_replanner.hpp"
#include "socnav/planner/map_loader.hpp"
#include "socnav/planner/mdp_planner.hpp"
#include "socnav/planner/obstacle_map.hpp"
#include "socnav/planner/path_follower.hpp"
#include "socnav/planner/path_smoother.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace socnav::planner {

enum class NavigationState : std::uint8_t {
  kNoMap,
  kIdle,         // a map, no goal
  kPlanPending,  // a new goal waits for the plan stage
  kFollowing,
  kArrived,
  kFailed,     // the goal cannot be reached from where the robot is
  kCancelled,  // the operator cancelled the goal
};
const char* to_string(NavigationState state);

// The goal's state as the operator sees it (the command channel's telemetry).
enum class GoalState : std::uint8_t { kNone, kActive, kReached, kUnreachable, kCancelled };
GoalState goal_state(NavigationState state);
const char* to_string(GoalState state);

// A person as the planner sees one: a position in the map's frame, in metres.
struct PersonPosition {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.0;  // the cells to keep clear round them; 0: the configured person_radius_m
};

struct NavigationOptions {
  double person_radius_m = 0.5;  // cells within this of a person are taken (value 2)
  // The social model's cell (the paper's 0.75 m); 0: the planning grid's own. The Avoid replan's
  // local window is `replan_window_cells` of these (the paper's 10 x 10), on the planning grid.
  double social_cell_m = 0.0;
  std::int32_t replan_window_cells = 10;
  MapLoadOptions map;
  MdpOptions mdp;
  SmoothingOptions smoothing;
  FollowerOptions follower;
};

class Navigation {
 public:
  void configure(const NavigationOptions& options) { options_ = options; }

  // Initialisation: a map_server map from disk, or a map given pixel by pixel (PixelState
  // values, row 0 at the bottom).
  hal::Result<LoadedMap> load_map_file(const char* yaml_path);
  hal::Status set_map(std::uint32_t width, std::uint32_t height, double resolution_m,
                      double origin_x_m, double origin_y_m, std::span<const std::uint8_t> states);

  // Whether a goal at (x, y) could be set and reached from the robot at (robot_x, robot_y): on
  // the map, clear of obstacles, in the robot's region of the grid. Changes nothing.
  hal::Status check_goal(double x_m, double y_m, double robot_x_m, double robot_y_m) const;
  // Whether (x, y) is on the map and clear of obstacles by the robot's radius.
  hal::Status check_free(double x_m, double y_m) const;
  // A new goal in world metres: checked against the grid now, planned by the next plan().
  hal::Status set_goal(double x_m, double y_m);
  // Drops the goal: the robot holds where it is (kCancelled until the next goal).
  void cancel();
  // Plans from (x, y) to the goal: MDP policy, grid path, smoothed path. Fixed memory.
  hal::Status plan(double x_m, double y_m);
  // The Avoid action: marks `people` in the grid's dynamic layer and replans round them from the
  // robot's pose, on the local window first and on the whole map when the window has no way.
  // Fixed memory. On failure the robot keeps the path it had (and the caller holds it).
  hal::Status avoid(std::span<const PersonPosition> people, double x_m, double y_m);
  bool last_avoid_was_local() const { return last_avoid_local_; }
  // Avoid calls whose people did not all fit the grid's person layer.
  std::uint32_t person_layer_overflows() const { return person_layer_overflows_; }

  // The follower's command for the robot at this pose (marks arrival).
  FollowerCommand follow(double x_m, double y_m, double yaw_rad, const FollowerTarget& target = {});

  NavigationState state() const { return state_; }
  const PlanningGrid& grid() const { return grid_; }
  const ObstacleMap& map() const { return map_; }
  // Changes with every map loaded or set: what was built from the map (the localiser's
  // likelihood field) is rebuilt when it differs.
  std::uint32_t map_version() const { return map_version_; }
  const MdpPlanner& mdp() const { return mdp_; }
  const GridPath& grid_path() const { return grid_path_; }
  // The social model's cells over the map (of 0 m before a map), and the grid path in them
  // (changes with the path).
  CellFrame social_frame() const;
  const GridPath& social_path() const { return social_path_; }
  const SmoothPath& path() const { return path_; }
  double goal_x_m() const { return goal_x_m_; }
  double goal_y_m() const { return goal_y_m_; }
  std::uint32_t plans() const { return plans_; }
  // The heap the last map's loading took (temporaries of the file's parsing; the grids are
  // static).
  std::uint64_t map_heap_bytes() const { return map_heap_bytes_; }
  // Changes whenever the grid path does (a plan, or an Avoid replan).
  std::uint32_t path_version() const { return path_version_; }

 private:
  GridCell start_cell(GridCell cell, double x_m, double y_m) const;
  hal::Status smooth_and_follow(double x_m, double y_m);
  // The goal (x, y) cannot be reached from the robot: the error, with what separates them.
  hal::Error unreachable(double x_m, double y_m, double robot_x_m, double robot_y_m) const;
  // The Avoid replan's window side in planning cells.
  std::int32_t replan_window_side() const;

  NavigationOptions options_;
  NavigationState state_ = NavigationState::kNoMap;
  double goal_x_m_ = 0.0;
  double goal_y_m_ = 0.0;
  std::uint32_t plans_ = 0;
  std::uint32_t path_version_ = 0;
  ObstacleMap map_;
  PlanningGrid grid_;
  GridRegions regions_;
  FreeSpaceRegions free_space_;
  MdpPlanner mdp_;
  PathSmoother smoother_;
  GridPath grid_path_;
  GridPath replanned_;
  GridPath social_path_;
  SmoothPath path_;
  PathFollower follower_;
  LocalReplanner local_;
  bool last_avoid_local_ = false;
  std::uint64_t map_heap_bytes_ = 0;
  std::uint32_t map_version_ = 0;
  std::uint32_t person_layer_overflows_ = 0;
};

}  // namespace socnav::planner
