# socnav_sim on a map_server map: drives to a reachable goal; refuses an unreachable goal, a goal
# in a wall and a broken map with exit status 2 and a message that says why.
set(maps ${SOURCE_DIR}/tests/data/maps)
execute_process(COMMAND ${PROGRAM} --map ${maps}/depot.yaml --start 2,2 --goal 28,13
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "reached goal 1/1" reached)
if(NOT rc EQUAL 0 OR reached EQUAL -1)
  message(FATAL_ERROR "depot run failed (${rc}):\n${out}\n${err}")
endif()

function(expect_refusal what expected)
  execute_process(COMMAND ${PROGRAM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "${expected}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "${what}: expected exit 2 and '${expected}', got ${rc}:\n${err}")
  endif()
endfunction()
expect_refusal("goal in a wall" "obstacle" --map ${maps}/depot.yaml --start 2,2 --goal 0.1,0.1)
expect_refusal("goal off the map" "outside the map" --map ${maps}/depot.yaml --start 2,2 --goal 80,13)
expect_refusal("missing map" "cannot read" --map ${maps}/nothing.yaml --start 2,2 --goal 3,3)
expect_refusal("no goal" "--goal" --map ${maps}/depot.yaml --start 2,2)
expect_refusal("a scenario with a map" "--scenario and --map"
               --map ${maps}/depot.yaml --start 2,2 --goal 28,13 --scenario paper)
