# socnav::firmware: the executive, the stages, the supervisor, the command channel,
# configuration and reports: everything the robot program runs, and nothing of the simulator.
socnav_add_library(firmware
  src/camera_people.cpp
  src/base_link_config.cpp
  src/base_report.cpp
  src/command.cpp
  src/command_channel.cpp
  src/config_file.cpp
  src/config_schema.cpp
  src/cycle_decision.cpp
  src/dry_run_base.cpp
  src/executive.cpp
  src/firmware.cpp
  src/flight_recorder.cpp
  src/json_writer.cpp
  src/latency_histogram.cpp
  src/localise_stage.cpp
  src/map_frame.cpp
  src/memory_report.cpp
  src/operator_commands.cpp
  src/people_stages.cpp
  src/vision_stages.cpp
  src/protective_field.cpp
  src/recorded_event.cpp
  src/recorded_values.cpp
  src/recording_file.cpp
  src/recording_taps.cpp
  src/recording_triggers.cpp
  src/recording_writer.cpp
  src/realtime_start.cpp
  src/replay_io.cpp
  src/replayer.cpp
  src/report_file.cpp
  src/stage_stats.cpp
  src/stages.cpp
  src/supervisor.cpp
  src/timing_report.cpp)
target_link_libraries(socnav_firmware
  PUBLIC socnav::hal socnav::drivers socnav::perception socnav::planner
  PRIVATE yaml-cpp)
# yaml-cpp reports errors by throwing: the configuration reader is built with exceptions and RTTI.
set_source_files_properties(src/config_file.cpp PROPERTIES COMPILE_OPTIONS "-fexceptions;-frtti")

# socnav::sim_session: the firmware on the simulated world (the session, the SCIP link to the
# emulator) and the simulator's evaluation (wait distances, navigation figures, pictures, the
# trajectory replay). socnav_sim and the tools link it; socnav_fw does not.
add_subdirectory(sim)

add_library(socnav_cli STATIC app/cli.cpp app/batch_progress.cpp)
target_link_libraries(socnav_cli PUBLIC socnav::hal PRIVATE socnav_loop_options)
target_include_directories(socnav_cli PUBLIC app)

# Links `library` into `target` where `option` is on, and defines `macro` 1 there, 0 elsewhere: a
# program that can use an optional part says so in its own words when the build lacks it.
function(socnav_link_optional target option library macro)
  if(${option})
    target_link_libraries(${target} PRIVATE ${library})
    target_compile_definitions(${target} PRIVATE ${macro}=1)
  else()
    target_compile_definitions(${target} PRIVATE ${macro}=0)
  endif()
endfunction()

# The gaze stage's face finder as configured (a learned one needs OpenCV), for both programs.
add_library(socnav_camera_finders STATIC app/camera_finders.cpp)
target_link_libraries(socnav_camera_finders PUBLIC socnav::firmware PRIVATE socnav_loop_options)
target_include_directories(socnav_camera_finders PUBLIC app)
socnav_link_optional(socnav_camera_finders SOCNAV_WITH_OPENCV socnav::perception_vision SOCNAV_HAS_OPENCV)

# The robot program: the loop on the configured devices.
add_executable(socnav_fw app/socnav_fw.cpp)
target_link_libraries(socnav_fw PRIVATE socnav::firmware socnav_cli socnav_camera_finders
                                        socnav_loop_options)
socnav_link_optional(socnav_fw SOCNAV_WITH_OPENNI2 socnav::xtion SOCNAV_HAS_XTION)

# Replays a flight recording through the firmware's own code and checks every decision.
add_executable(socnav_replay app/socnav_replay.cpp)
target_link_libraries(socnav_replay PRIVATE socnav::firmware socnav_cli socnav_loop_options)

# The operator's client of the command channel (both programs).
add_executable(socnav_ctl app/socnav_ctl.cpp)
target_link_libraries(socnav_ctl PRIVATE socnav::drivers socnav_cli socnav_loop_options)

# The firmware on the simulated world.
add_executable(socnav_sim app/socnav_sim.cpp)
target_link_libraries(socnav_sim PRIVATE socnav::sim_session socnav_cli socnav_camera_finders
                                         socnav_loop_options)

# The evaluation and diagnostic tools.
add_subdirectory(tools)
