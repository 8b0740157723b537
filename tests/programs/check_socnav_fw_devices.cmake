# socnav_fw with the robot's configuration names each device this build cannot open and exits
# non-zero instead of pretending to run. Also: a broken configuration is refused by name.
execute_process(COMMAND ${PROGRAM} --config ${CONFIG} --cycles 5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "socnav_fw ran without its devices:\n${out}")
endif()
foreach(device "lidar: driver 'hokuyo_scip'" "camera: driver 'openni2'" "base: driver 'canopen'")
  string(FIND "${err}" "${device}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "socnav_fw did not name '${device}':\n${err}")
  endif()
endforeach()

set(bad ${CMAKE_CURRENT_BINARY_DIR}/bad_config.yaml)
file(WRITE ${bad} "loop:\n  period_us: 99\n")
execute_process(COMMAND ${PROGRAM} --config ${bad} RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "bad_config.yaml:2: loop.period_us" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "socnav_fw accepted or misreported a bad config (${rc}):\n${err}")
endif()
