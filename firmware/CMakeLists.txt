# socnav::firmware: the executive, the supervisor, configuration, reports, and the programs.
socnav_add_library(firmware
  src/config_file.cpp
  src/config_schema.cpp
  src/executive.cpp
  src/firmware.cpp
  src/json_writer.cpp
  src/latency_histogram.cpp
  src/memory_report.cpp
  src/navigation.cpp
  src/navigation_summary.cpp
  src/people_stages.cpp
  src/protective_field.cpp
  src/report_file.cpp
  src/run_svg.cpp
  src/sim_lidar_link.cpp
  src/social_planner.cpp
  src/sim_session.cpp
  src/stage_stats.cpp
  src/stages.cpp
  src/supervisor.cpp
  src/timing_report.cpp
  src/trajectory_eval.cpp)
target_link_libraries(socnav_firmware
  PUBLIC socnav::hal socnav::hal_sim socnav::drivers socnav::scip_emulator socnav::perception
         socnav::planner
  PRIVATE yaml-cpp)
# yaml-cpp reports errors by throwing: its one user is built with exceptions and RTTI.
set_source_files_properties(src/config_file.cpp PROPERTIES COMPILE_OPTIONS "-fexceptions;-frtti")

add_library(socnav_cli STATIC app/cli.cpp app/scan_file.cpp)
target_link_libraries(socnav_cli PUBLIC socnav::hal PRIVATE socnav_loop_options)
target_include_directories(socnav_cli PUBLIC app)

foreach(program socnav_sim socnav_fw despot_bench scip_probe laser_eval leg_train trajectory_eval)
  add_executable(${program} app/${program}.cpp)
  target_link_libraries(${program} PRIVATE socnav::firmware socnav_cli socnav_loop_options)
endforeach()
