# socnav::hal: hardware interfaces, value types and platform utilities.
socnav_add_library(hal
  src/alloc_counter.cpp
  src/clock.cpp
  src/event_log.cpp
  src/realtime.cpp
  src/static_arena.cpp
  src/strings.cpp)
target_link_libraries(socnav_hal PUBLIC Eigen3::Eigen)
# A replaced operator new must be able to throw std::bad_alloc.
set_source_files_properties(src/alloc_counter.cpp PROPERTIES COMPILE_OPTIONS "-fexceptions")

add_subdirectory(sim)
