# Google Benchmark programs (host only; not run by CTest: run them by hand, see README.md).
add_executable(loop_bench loop_bench.cpp)
target_link_libraries(loop_bench PRIVATE socnav::firmware benchmark::benchmark socnav_build_options)
