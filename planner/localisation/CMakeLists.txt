# socnav::planner_localisation: Monte Carlo localisation on the map (odometry motion model,
# likelihood field, KLD-sampling, augmented MCL).
socnav_add_library(planner_localisation
  src/kld_bins.cpp
  src/likelihood_field.cpp
  src/monte_carlo_localiser.cpp
  src/odometry_motion_model.cpp)
target_link_libraries(socnav_planner_localisation PUBLIC socnav::planner_global socnav::hal)
