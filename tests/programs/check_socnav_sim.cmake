# socnav_sim on the paper scenario writes a JSON report with the contract's keys, and reports no
# heap allocation after init. Run with -DPROGRAM=... -DOUT=...
execute_process(COMMAND ${PROGRAM} --scenario paper --runs 2 --seed 3 --json ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "socnav_sim failed (${rc}):\n${out}\n${err}")
endif()
foreach(line "socnav-timing v1" "END" "navigation:")
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "socnav_sim output lacks '${line}':\n${out}")
  endif()
endforeach()
file(READ ${OUT} json)
foreach(path "navigation;runs" "navigation;reached_goal" "navigation;collisions" "navigation;steps_mean"
             "navigation;steps_std" "navigation;wait_distance_aware_mean_m"
             "navigation;wait_distance_non_aware_mean_m" "navigation;collisions_walker"
             "navigation;min_person_distance_m" "navigation;closest_unaware_approach_mean_m"
             "navigation;proxemic_share;intimate" "navigation;proxemic_share;personal"
             "navigation;proxemic_share;social" "navigation;time_to_goal_mean_s"
             "timing;period_us" "timing;cycles"
             "timing;deadline_misses" "memory;static_bytes"
             "localisation;position_error_mean_m" "localisation;position_error_p95_m"
             "localisation;heading_error_p95_deg" "localisation;lost_cycles")
  string(JSON value ERROR_VARIABLE missing GET "${json}" ${path})
  if(missing)
    message(FATAL_ERROR "report lacks ${path}: ${missing}")
  endif()
endforeach()
string(JSON stage_count LENGTH "${json}" timing stages)
if(NOT stage_count EQUAL 11)
  message(FATAL_ERROR "report has ${stage_count} stages, expected 11")
endif()
foreach(key name budget_us count p50_us p99_us max_us overruns)
  string(JSON value ERROR_VARIABLE missing GET "${json}" timing stages 0 ${key})
  if(missing)
    message(FATAL_ERROR "stage entry lacks ${key}")
  endif()
endforeach()
string(JSON runs GET "${json}" navigation runs)
string(JSON cycles GET "${json}" timing cycles)
string(JSON heap GET "${json}" memory heap_allocations_after_init)
if(NOT runs EQUAL 2 OR cycles LESS 2 OR NOT heap EQUAL 0)
  message(FATAL_ERROR "unexpected report: runs=${runs} cycles=${cycles} heap=${heap}")
endif()

# The batch's progress line goes to a terminal only: none in the captured output above, and one
# under a pseudo-terminal (util-linux's script), where it counts the runs.
string(FIND "${err}${out}" "run 1 of 2" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "socnav_sim printed progress into a pipe:\n${err}")
endif()
find_program(SCRIPT script)
if(SCRIPT)
  execute_process(COMMAND ${SCRIPT} -qec "${PROGRAM} --scenario empty --runs 3 --seed 1" /dev/null
                  RESULT_VARIABLE rc OUTPUT_VARIABLE tty_out ERROR_VARIABLE tty_err TIMEOUT 120)
  string(FIND "${tty_out}" "run 3 of 3" at)
  if(NOT rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "no progress line on a terminal (${rc}):\n${tty_out}\n${tty_err}")
  endif()
endif()
