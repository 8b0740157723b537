# socnav::planner: occupancy grid and map loading, the MDP global planner, spline smoothing, the
# DESPOT solver, the social-navigation POMDP, the belief filter and the path follower.
# May include hal/ and Eigen only.
add_library(socnav_planner INTERFACE)
add_library(socnav::planner ALIAS socnav_planner)
target_link_libraries(socnav_planner INTERFACE socnav::hal)
