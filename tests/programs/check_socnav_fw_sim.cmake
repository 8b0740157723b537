# socnav_fw on the simulated devices runs paced in real time for 20 cycles (2 s) and reports its
# start jitter.
execute_process(COMMAND ${PROGRAM} --config ${CONFIG} --cycles 20 --json ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "socnav_fw failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${OUT} json)
string(JSON cycles GET "${json}" timing cycles)
string(JSON jitter GET "${json}" timing jitter_p99_us)
if(NOT cycles EQUAL 20 OR jitter STREQUAL "null")
  message(FATAL_ERROR "unexpected report: cycles=${cycles} jitter=${jitter}")
endif()
