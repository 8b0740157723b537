# GoogleTest suites under CTest. Cross builds run the same suites under qemu-user through
# CMAKE_CROSSCOMPILING_EMULATOR; tests are discovered at test time so the build never runs them.
include(GoogleTest)

# GoogleTest's header is most of a small test's compile time: the suites share one precompiled
# copy, built with the first suite (the same flags for all of them).
set(socnav_pch_owner "")

# OpenNI2 never frees what its device drivers (loaded with dlopen) allocate, and LeakSanitizer
# reports it at exit, in modules already unloaded, where no suppression can name them. The tests
# that start OpenNI2 keep every other sanitizer check, without leak detection.
set(socnav_openni2_env "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(socnav_openni2_env "ASAN_OPTIONS=detect_leaks=0")
endif()

function(socnav_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main
                        socnav_build_options)
  target_compile_definitions(${name} PRIVATE SOCNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(socnav_pch_owner STREQUAL "")
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
    set(socnav_pch_owner ${name} PARENT_SCOPE)
  else()
    target_precompile_headers(${name} REUSE_FROM ${socnav_pch_owner})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "${T_ENVIRONMENT}")
endfunction()

socnav_add_test(hal_tests
  SOURCES
    unit/hal/alloc_counter_test.cpp
    unit/hal/event_log_test.cpp
    unit/hal/random_test.cpp
    unit/hal/realtime_test.cpp
    unit/hal/ring_buffer_test.cpp
    unit/hal/static_arena_test.cpp
    unit/hal/static_vector_test.cpp
    unit/hal/triple_buffer_test.cpp
  LIBS socnav::hal)

socnav_add_test(driver_tests
  SOURCES
    unit/drivers/can_port_test.cpp
    unit/drivers/canopen_base_test.cpp
    unit/drivers/drive_pdo_test.cpp
    unit/drivers/frame_copy_test.cpp
    unit/drivers/canopen_frames_test.cpp
    unit/drivers/cia402_test.cpp
    unit/drivers/heartbeat_monitor_test.cpp
    unit/drivers/twin_caster_test.cpp
    unit/drivers/scip_codec_test.cpp
    unit/drivers/scip_fuzz_test.cpp
    unit/drivers/hokuyo_lidar_test.cpp
    unit/drivers/ipv4_test.cpp
    unit/drivers/scip_reply_test.cpp
  LIBS socnav::drivers socnav::scip_emulator socnav::base_sim socnav::hal_sim socnav::xtion_frames)

socnav_add_test(perception_tests
  SOURCES
    unit/perception/awareness_test.cpp
    unit/perception/blazeface_decoder_test.cpp
    unit/perception/clear_mot_test.cpp
    unit/perception/eye_centre_test.cpp
    unit/perception/free_space_grid_test.cpp
    unit/perception/gaze_rule_test.cpp
    unit/perception/camera_worker_test.cpp
    unit/perception/head_gaze_test.cpp
    unit/perception/leg_detector_test.cpp
    unit/perception/measurement_fusion_test.cpp
    unit/perception/person_tracker_test.cpp
    unit/perception/sliced_person_search_test.cpp
    unit/perception/yolo_decoder_test.cpp
  LIBS socnav::perception socnav::perception_eval socnav::hal_sim)

if(SOCNAV_WITH_OPENNI2)
  socnav_add_test(xtion_tests
    SOURCES
      unit/xtion/xtion_camera_test.cpp
    LIBS socnav::xtion ${OPENNI2_LIBRARY}
    ENVIRONMENT ${socnav_openni2_env})
  # The test records with OpenNI2's own Recorder.
  target_include_directories(xtion_tests SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIR})
endif()

if(SOCNAV_WITH_OPENCV)
  socnav_add_test(vision_tests
    SOURCES
      unit/vision/face_detector_test.cpp
      unit/vision/face_finder_test.cpp
      unit/vision/person_finder_test.cpp
    LIBS socnav::perception_vision socnav::hal_sim)
endif()

socnav_add_test(sim_tests
  SOURCES
    unit/sim/scenario_test.cpp
    unit/sim/sim_base_test.cpp
    unit/sim/sim_camera_test.cpp
    unit/sim/sim_lidar_test.cpp
    unit/sim/sim_map_test.cpp
    unit/sim/sim_world_test.cpp
    unit/sim/social_force_test.cpp
  LIBS socnav::hal_sim socnav::sim_session)

socnav_add_test(planner_tests
  SOURCES
    unit/planner/continuous_social_model_test.cpp
    unit/planner/despot_test.cpp
    unit/planner/free_space_regions_test.cpp
    unit/planner/grid_path_test.cpp
    unit/planner/laser_tag_test.cpp
    unit/planner/local_replanner_test.cpp
    unit/planner/map_loader_test.cpp
    unit/planner/map_metadata_test.cpp
    unit/planner/mdp_planner_test.cpp
    unit/planner/monte_carlo_localiser_test.cpp
    unit/planner/obstacle_map_test.cpp
    unit/planner/odometry_motion_model_test.cpp
    unit/planner/path_follower_test.cpp
    unit/planner/path_smoother_test.cpp
    unit/planner/pgm_image_test.cpp
    unit/planner/planning_grid_test.cpp
    unit/planner/people_belief_test.cpp
    unit/planner/social_model_test.cpp
    unit/planner/give_way_test.cpp
    unit/planner/passage_test.cpp
    unit/planner/walker_guard_test.cpp
  LIBS socnav::planner socnav::despot_benchmarks)

socnav_add_test(firmware_tests
  SOURCES
    unit/firmware/cli_test.cpp
    unit/firmware/command_channel_test.cpp
    unit/firmware/command_test.cpp
    unit/firmware/config_file_test.cpp
    unit/firmware/dry_run_base_test.cpp
    unit/firmware/executive_test.cpp
    unit/firmware/flight_recorder_test.cpp
    unit/firmware/json_writer_test.cpp
    unit/firmware/latency_histogram_test.cpp
    unit/firmware/map_frame_test.cpp
    unit/firmware/navigation_test.cpp
    unit/firmware/protective_field_test.cpp
    unit/firmware/stages_test.cpp
    unit/firmware/supervisor_test.cpp
  LIBS socnav::firmware socnav::hal_sim socnav_cli)

socnav_add_test(sim_session_tests
  SOURCES
    unit/firmware/localisation_loop_test.cpp
    unit/firmware/navigation_summary_test.cpp
    unit/firmware/planner_comparison_test.cpp
    unit/firmware/recorded_crowd_test.cpp
    unit/firmware/replay_test.cpp
    unit/firmware/run_metrics_test.cpp
    unit/firmware/scenario_file_test.cpp
    unit/firmware/sim_session_test.cpp
    unit/firmware/trajectory_eval_test.cpp
  LIBS socnav::sim_session)

if(NOT CMAKE_CROSSCOMPILING)
  # The programs, as a user runs them (host only: they are the same code as above).
  # A port of this build tree's own, so that two trees tested at once do not meet.
  string(MD5 tree_hash "${CMAKE_BINARY_DIR}")
  string(SUBSTRING "${tree_hash}" 0 4 tree_hex)
  math(EXPR emulator_port "40000 + (0x${tree_hex} % 20000)")
  add_test(NAME scip_probe_against_emulator
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:scip_probe>
            -DEMULATOR=$<TARGET_FILE:scip_emulator> -DPORT=${emulator_port}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_scip_probe.cmake)
  add_test(NAME socnav_sim_paper_json
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:socnav_sim> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/paper.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_sim.cmake)
  # The navigation figures, recomputed from the trace by the script beside the tools.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME socnav_sim_trace_recomputes_the_figures
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:socnav_sim> -DPYTHON=${Python3_EXECUTABLE}
              -DSCRIPT=${PROJECT_SOURCE_DIR}/firmware/tools/trace_metrics.py
              -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/socnav_sim_trace
              -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_sim_trace.cmake)
    # The oracle's search on hand-made traces whose answers are known.
    add_test(NAME trace_oracle_on_hand_made_traces
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_trace_oracle.py
              ${PROJECT_SOURCE_DIR}/firmware/tools/trace_oracle.py
              ${CMAKE_CURRENT_BINARY_DIR}/trace_oracle)
  else()
    message(WARNING "no Python 3: the trace scripts' checks (trace_metrics.py, trace_oracle.py) "
                    "are not run")
  endif()
  add_test(NAME socnav_sim_map
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:socnav_sim> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/socnav_sim_map
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_sim_map.cmake)
  add_test(NAME map_routes_on_real_maps
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:map_routes> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_map_routes.cmake)
  add_test(NAME socnav_replay_repeats_a_recorded_run
    COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:socnav_sim> -DREPLAY=$<TARGET_FILE:socnav_replay>
            -DMAP=${PROJECT_SOURCE_DIR}/tests/data/maps/depot.yaml
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/socnav_replay
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_replay.cmake)
  add_test(NAME socnav_fw_names_missing_devices
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:socnav_fw>
            -DMAP=${PROJECT_SOURCE_DIR}/tests/data/maps/depot.yaml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_fw_devices.cmake)
  add_test(NAME laser_eval_scores_as_the_benchmark
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:laser_eval>
            -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data/laser_eval -DOUT=${CMAKE_CURRENT_BINARY_DIR}/laser_eval
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_laser_eval.cmake)
  if(SOCNAV_WITH_OPENCV)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/gaze_eval)
    add_test(NAME gaze_eval_on_a_portrait_and_synthetic_eyes
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:gaze_eval> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gaze_eval
              -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_gaze_eval.cmake)
  endif()
  # The two programs with their command channel, in real time, as an operator runs them.
  math(EXPR command_port "${emulator_port} + 1")
  math(EXPR robot_lidar_port "${emulator_port} + 2")
  math(EXPR robot_command_port "${emulator_port} + 3")
  add_test(NAME socnav_sim_realtime_command_channel
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_sim_realtime.sh
            $<TARGET_FILE:socnav_sim> $<TARGET_FILE:socnav_ctl> ${command_port}
            ${CMAKE_CURRENT_BINARY_DIR}/sim_realtime)
  add_test(NAME socnav_fw_dry_run_against_scip_peer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_fw_robot.sh
            $<TARGET_FILE:socnav_fw> $<TARGET_FILE:socnav_ctl> $<TARGET_FILE:scip_emulator>
            ${robot_lidar_port} ${robot_command_port} ${PROJECT_SOURCE_DIR}/tests/data/maps/depot.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/fw_robot $<TARGET_FILE:socnav_replay>)
  set_tests_properties(socnav_sim_realtime_command_channel socnav_fw_dry_run_against_scip_peer
                       PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  if(SOCNAV_WITH_OPENNI2)
    add_test(NAME socnav_fw_dry_run_with_the_dummy_camera
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_socnav_fw_robot.sh
              $<TARGET_FILE:socnav_fw> $<TARGET_FILE:socnav_ctl> $<TARGET_FILE:scip_emulator>
              ${robot_lidar_port} ${robot_command_port} ${PROJECT_SOURCE_DIR}/tests/data/maps/depot.yaml
              ${CMAKE_CURRENT_BINARY_DIR}/fw_robot_camera $<TARGET_FILE:socnav_replay> dummy)
    set_tests_properties(socnav_fw_dry_run_with_the_dummy_camera PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
                         ENVIRONMENT "${socnav_openni2_env}")
    # It configures an OpenNI2 camera, which starts OpenNI2.
    set_tests_properties(socnav_fw_names_missing_devices PROPERTIES ENVIRONMENT "${socnav_openni2_env}")
  endif()
  find_program(SOCNAV_DPKG_DEB dpkg-deb)
  if(SOCNAV_DPKG_DEB)
    add_test(NAME socnav_debian_package
      COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_package.cmake)
  endif()
  # The robot program carries no simulator: no symbol of the simulated world, the session or the
  # SCIP emulator is in its binary.
  add_test(NAME socnav_fw_links_no_simulator
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:socnav_fw> -DSIM=$<TARGET_FILE:socnav_sim>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_no_simulator.cmake)
endif()

if(SOCNAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
