# planner/: four libraries, each from its own CMake file, none including perception/ (firmware/
# maps tracked people into the planner's own PersonReport):
#   socnav::despot          the generic DESPOT solver and particle belief (header-only templates)
#   socnav::planner_global  maps, the planning grid, the MDP, the spline, the replan, the follower
#   socnav::planner_social  the social POMDP models, the people belief, the walker guard
#   socnav::planner_localisation  Monte Carlo localisation on the map
# socnav::planner is all four, what the loop links. The DESPOT benchmark models (Tag, LaserTag,
# RockSample) are socnav::despot_benchmarks, for despot_bench and the tests only.
add_subdirectory(despot)
add_subdirectory(global)
add_subdirectory(social)
add_subdirectory(localisation)

add_library(socnav_planner INTERFACE)
add_library(socnav::planner ALIAS socnav_planner)
target_link_libraries(socnav_planner INTERFACE socnav::planner_global socnav::planner_social
                                               socnav::planner_localisation socnav::despot)
