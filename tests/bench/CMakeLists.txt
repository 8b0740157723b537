# Google Benchmark programs (host only; not run by CTest: run them by hand, see README.md).
foreach(bench localiser_bench loop_bench perception_bench planner_bench solver_bench)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE socnav::sim_session benchmark::benchmark socnav_build_options)
  target_compile_definitions(${bench} PRIVATE SOCNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(solver_bench PRIVATE socnav::despot_benchmarks)
target_link_libraries(perception_bench PRIVATE socnav::perception_eval)

if(SOCNAV_WITH_OPENCV)
  add_executable(vision_bench vision_bench.cpp)
  target_link_libraries(vision_bench PRIVATE socnav::perception_vision benchmark::benchmark
                        socnav_build_options)
endif()
