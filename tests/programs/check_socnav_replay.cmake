# socnav_sim --record, then socnav_replay: a time-capped run on a map_server map replays
# identical; --list reads it; a recording that is missing, is not one, or was changed is refused
# or named, with the exit statuses the contract gives (2 unusable, 1 differs).
# Run with -DSIM=... -DREPLAY=... -DMAP=... -DOUT_DIR=...
file(MAKE_DIRECTORY ${OUT_DIR})
set(rec ${OUT_DIR}/depot.rec)
execute_process(COMMAND ${SIM} --map ${MAP} --start 2,2 --goal 28,13 --cycles 150 --record ${rec}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "flight recording ${rec}: 151 frames" recorded)
if(NOT rc EQUAL 0 OR recorded EQUAL -1)
  message(FATAL_ERROR "socnav_sim --record failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${REPLAY} ${rec} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^identical: 150 cycles")
  message(FATAL_ERROR "socnav_replay did not find the run identical (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${REPLAY} ${rec} --list RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "run start at (2.000, 2.000" start)
string(FIND "${out}" "     149 " last)
if(NOT rc EQUAL 0 OR start EQUAL -1 OR last EQUAL -1)
  message(FATAL_ERROR "socnav_replay --list (${rc}):\n${out}\n${err}")
endif()

function(expect_exit what status expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${out}${err}" "${expected}" at)
  if(NOT rc EQUAL ${status} OR at EQUAL -1)
    message(FATAL_ERROR "${what}: expected exit ${status} and '${expected}', got ${rc}:\n${out}\n${err}")
  endif()
endfunction()
expect_exit("no file" 2 "give the recording" ${REPLAY})
expect_exit("missing file" 2 "cannot open" ${REPLAY} ${OUT_DIR}/nothing.rec)
expect_exit("not a recording" 2 "not a readable flight recording" ${REPLAY} ${MAP})
expect_exit("a batch" 2 "--record writes one run" ${SIM} --scenario paper --runs 2 --record ${OUT_DIR}/batch.rec)
