socnav_add_library(sim_session
  src/batch_svg.cpp
  src/camera_model_person_finder.cpp
  src/navigation_summary.cpp
  src/planner_comparison.cpp
  src/recorded_crowd.cpp
  src/run_metrics.cpp
  src/run_svg.cpp
  src/run_trace.cpp
  src/time_strip.cpp
  src/scenario_file.cpp
  src/sim_base_link.cpp
  src/sim_lidar_link.cpp
  src/sim_session.cpp
  src/trace_file.cpp
  src/trajectory_eval.cpp)
target_link_libraries(socnav_sim_session
  PUBLIC socnav::firmware socnav::hal_sim socnav::scip_emulator socnav::base_sim socnav::perception_eval
  PRIVATE yaml-cpp)
# yaml-cpp reports errors by throwing: the scenario reader is built with exceptions and RTTI.
set_source_files_properties(src/scenario_file.cpp PROPERTIES COMPILE_OPTIONS "-fexceptions;-frtti")
# The shipped scenarios: socnav_sim finds them by name in the source tree's folder.
target_compile_definitions(socnav_sim_session
  PRIVATE SOCNAV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/firmware/scenarios")
