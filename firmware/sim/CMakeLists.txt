socnav_add_library(sim_session
  src/camera_model_person_finder.cpp
  src/navigation_summary.cpp
  src/run_svg.cpp
  src/sim_lidar_link.cpp
  src/sim_session.cpp
  src/trajectory_eval.cpp)
target_link_libraries(socnav_sim_session
  PUBLIC socnav::firmware socnav::hal_sim socnav::scip_emulator socnav::perception_eval)
