# socnav_fw links no simulator code: `nm -C` finds none of the simulated world's, the simulator
# session's or the SCIP emulator's symbols in it, nor the DESPOT benchmark models' or the CLEAR MOT
# scorer's (evaluation, not the loop). The same check on socnav_sim finds the simulator's, so the
# check can fail.
find_program(NM nm REQUIRED)
# Members of the simulator's classes (a configuration enum such as SimLidarLinkKind is not code
# of the simulator).
set(simulator_symbols "socnav::hal::sim::" "socnav::firmware::SimSession::" "ScipEmulator::"
    "socnav::firmware::SimLidarLink::" "socnav::planner::despot::Tag::"
    "socnav::planner::despot::LaserTag::" "socnav::planner::despot::RockSample::"
    "socnav::perception::ClearMot::")
function(count_simulator_symbols binary out)
  execute_process(COMMAND ${NM} -C ${binary} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm ${binary} failed (${rc})")
  endif()
  set(found "")
  foreach(s ${simulator_symbols})
    string(FIND "${symbols}" "${s}" at)
    if(NOT at EQUAL -1)
      list(APPEND found "${s}")
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()
count_simulator_symbols(${PROGRAM} in_fw)
if(in_fw)
  message(FATAL_ERROR "socnav_fw carries simulator code: ${in_fw}")
endif()
count_simulator_symbols(${SIM} in_sim)
list(LENGTH in_sim n)
if(n LESS 3)
  message(FATAL_ERROR "the check is blind: socnav_sim shows only '${in_sim}'")
endif()
message(STATUS "socnav_fw: none of ${simulator_symbols}; socnav_sim: ${in_sim}")
