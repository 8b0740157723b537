# socnav::despot_benchmarks: the DESPOT papers' benchmark models (Tag, LaserTag, RockSample), as
# the papers define them; despot_bench and the solver's tests run them. Not in the loop.
socnav_add_library(despot_benchmarks
  src/laser_tag.cpp
  src/rock_sample.cpp
  src/tag.cpp
  src/tag_floor.cpp)
target_link_libraries(socnav_despot_benchmarks PUBLIC socnav::despot)
