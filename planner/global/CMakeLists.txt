# socnav::planner_global: ROS map_server maps, the obstacle map and its inflation, the paper's
# planning grid and its regions, the MDP global planner, the clamped cubic spline, the local-window
# replan of Avoid, the pure-pursuit follower, and Navigation, which composes them for a goal.
socnav_add_library(planner_global
  src/distance_field.cpp
  src/free_space_regions.cpp
  src/grid_path.cpp
  src/grid_regions.cpp
  src/local_replanner.cpp
  src/map_loader.cpp
  src/map_metadata.cpp
  src/mdp_planner.cpp
  src/navigation.cpp
  src/obstacle_map.cpp
  src/path_follower.cpp
  src/path_smoother.cpp
  src/pgm_image.cpp
  src/planning_grid.cpp)
target_link_libraries(socnav_planner_global PUBLIC socnav::hal)
