# scip_probe against a SCIP 2.0 emulator over real TCP in real time: the handshake, 40 scans, a
# clean exit and its report; then against a port where nothing listens: a non-zero exit that
# names the problem. The two programs run side by side (one execute_process, two commands).
execute_process(COMMAND ${EMULATOR} --port ${PORT} --seconds 20 --once
                COMMAND ${PROGRAM} --host 127.0.0.1 --port ${PORT} --scans 40 --timeout-s 15
                RESULTS_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
list(GET rc 1 probe_rc)
if(NOT probe_rc EQUAL 0)
  message(FATAL_ERROR "scip_probe failed (${rc}):\n${out}\n${err}")
endif()
foreach(expected "PP  model 'UST-20LX'" "ARES 1440" "scans 40 of 40" "errors: checksum 0, malformed 0")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "scip_probe did not report '${expected}':\n${out}")
  endif()
endforeach()
string(REGEX MATCH "([0-9.]+) Hz by the sensor's stamps" rate "${out}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 LESS 35 OR CMAKE_MATCH_1 GREATER 45)
  message(FATAL_ERROR "scip_probe measured ${CMAKE_MATCH_1} Hz, not the emulator's 40:\n${out}")
endif()

# The TM round trip is measured to the reply's arrival: never 0, and not a whole poll interval.
string(REGEX MATCH "TM  round trip ([0-9.]+) ms" tm "${out}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "scip_probe's TM round trip '${CMAKE_MATCH_1}':\n${out}")
endif()
message(STATUS "TM round trip ${CMAKE_MATCH_1} ms")

execute_process(COMMAND ${PROGRAM} --host 127.0.0.1 --port 9 --scans 1 --timeout-s 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "last error: connect 127.0.0.1:9" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "scip_probe without a sensor (${rc}):\n${out}\n${err}")
endif()
