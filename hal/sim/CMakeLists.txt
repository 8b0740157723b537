# socnav::hal_sim: the host-side HAL stub, a deterministic simulated world behind the HAL.
add_library(socnav_hal_sim STATIC
  src/scenario.cpp
  src/eye_renderer.cpp
  src/odometry_drift.cpp
  src/sim_base.cpp
  src/sim_camera.cpp
  src/sim_lidar.cpp
  src/sim_map.cpp
  src/sim_person.cpp
  src/sim_robot.cpp
  src/sim_world.cpp
  src/scenario_template.cpp
  src/social_force.cpp)
add_library(socnav::hal_sim ALIAS socnav_hal_sim)
target_include_directories(socnav_hal_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(socnav_hal_sim PUBLIC socnav::hal PRIVATE socnav_loop_options)
