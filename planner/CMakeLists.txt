# socnav::planner: occupancy grid and map loading, the MDP global planner, spline smoothing, the
# local replan, and (with the issues that follow) DESPOT, the social POMDP and the path follower.
# May include hal/ and Eigen only.
socnav_add_library(planner
  src/continuous_social_model.cpp
  src/despot/laser_tag.cpp
  src/despot/rock_sample.cpp
  src/despot/tag.cpp
  src/despot/tag_floor.cpp
  src/grid_path.cpp
  src/grid_regions.cpp
  src/local_replanner.cpp
  src/map_loader.cpp
  src/map_metadata.cpp
  src/mdp_planner.cpp
  src/obstacle_map.cpp
  src/path_follower.cpp
  src/path_smoother.cpp
  src/people_belief.cpp
  src/pgm_image.cpp
  src/planning_grid.cpp
  src/social_model.cpp
  src/walker_guard.cpp)
target_link_libraries(socnav_planner PUBLIC socnav::hal)
