# socnav::planner_social: the paper's social POMDP (grid) and its continuous variant as DESPOT
# models, the particle belief over the people, the walker guard, the give-way step, and the social planner
# (Go, Wait, Avoid) over them.
socnav_add_library(planner_social
  src/continuous_social_model.cpp
  src/give_way.cpp
  src/passage.cpp
  src/people_belief.cpp
  src/social_model.cpp
  src/continuous_social_strategy.cpp
  src/grid_social_strategy.cpp
  src/social_planner.cpp
  src/walker_guard.cpp)
target_link_libraries(socnav_planner_social PUBLIC socnav::despot socnav::planner_global)
