socnav_add_library(perception_eval src/clear_mot.cpp)
target_link_libraries(socnav_perception_eval PUBLIC socnav::perception)
