# The evaluation and diagnostic tools: they link the simulator's session and evaluation where they
# need them, and stay out of the robot program. Built next to the programs
# (build/<preset>/firmware/), where the README names them.
add_library(socnav_scan_file STATIC scan_file.cpp)
target_link_libraries(socnav_scan_file PUBLIC socnav::hal PRIVATE socnav_loop_options)
target_include_directories(socnav_scan_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

foreach(tool despot_bench fault_table laser_eval leg_train trajectory_eval scip_probe scip_emulator
             socnav_soak map_routes)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE socnav::sim_session socnav_cli socnav_scan_file
                        socnav_loop_options)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/firmware)
endforeach()
target_link_libraries(despot_bench PRIVATE socnav::despot_benchmarks)

if(SOCNAV_WITH_OPENCV)
  # gaze_eval reads images with OpenCV: built only with the vision stages.
  add_executable(gaze_eval gaze_eval.cpp)
  target_link_libraries(gaze_eval PRIVATE socnav::perception_vision socnav::perception_eval
                        socnav::firmware socnav_cli socnav_build_options)
  set_target_properties(gaze_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/firmware)
endif()
