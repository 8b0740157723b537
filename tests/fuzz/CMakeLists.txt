# libFuzzer targets, one for each input the firmware takes from outside (the `fuzz` preset:
# clang with -fsanitize=fuzzer,address,undefined). Each has a seed corpus of small, real
# examples; CTest runs each for SOCNAV_FUZZ_SECONDS from its corpus (new inputs go to the
# build tree, not the sources). A longer campaign: run the binary by hand (README, "Fuzzing").
set(SOCNAV_FUZZ_SECONDS 20 CACHE STRING "How long CTest runs each fuzz target")
add_custom_target(fuzz_targets)

# socnav_add_fuzzer(NAME SEEDS dir... LIBS lib...)
function(socnav_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SEEDS;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name})
  set(found ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${found})
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${SOCNAV_FUZZ_SECONDS} -rss_limit_mb=2048
                   -print_final_stats=1 ${found} ${F_SEEDS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
socnav_add_fuzzer(fuzz_scip SEEDS ${seeds}/scip LIBS socnav::drivers)
socnav_add_fuzzer(fuzz_can_master SEEDS ${seeds}/can_master LIBS socnav::base_sim socnav::hal_sim)
socnav_add_fuzzer(fuzz_command SEEDS ${seeds}/command LIBS socnav::firmware)
socnav_add_fuzzer(fuzz_config SEEDS ${seeds}/config LIBS socnav::firmware)
socnav_add_fuzzer(fuzz_map SEEDS ${seeds}/map LIBS socnav::planner)
socnav_add_fuzzer(fuzz_recording SEEDS ${seeds}/recording LIBS socnav::firmware)
socnav_add_fuzzer(fuzz_xtion_frame SEEDS ${seeds}/xtion_frame LIBS socnav::xtion_frames)
socnav_add_fuzzer(fuzz_scenario SEEDS ${seeds}/scenario LIBS socnav::sim_session)
