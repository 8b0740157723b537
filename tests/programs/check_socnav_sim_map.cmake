# socnav_sim on a map_server map: drives to a reachable goal (printing no "nan"); refuses an
# unreachable goal, a goal in a wall and a broken map with exit status 2 and a message that says
# why.
set(maps ${SOURCE_DIR}/tests/data/maps)
execute_process(COMMAND ${PROGRAM} --map ${maps}/depot.yaml --start 2,2 --goal 28,13
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "reached goal 1/1" reached)
if(NOT rc EQUAL 0 OR reached EQUAL -1)
  message(FATAL_ERROR "depot run failed (${rc}):\n${out}\n${err}")
endif()
# Nobody about: the figures about people have nothing to measure, and say so ("-"), never "nan".
string(FIND "${out}" "nan" nan_at)
if(NOT nan_at EQUAL -1)
  message(FATAL_ERROR "a figure with nothing to measure printed as nan:\n${out}")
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

# People on a map come from a scenario file that names the map (beside it: a relative path).
file(MAKE_DIRECTORY ${OUT_DIR}/scenarios)
file(WRITE ${OUT_DIR}/scenarios/depot_people.yaml
"map: {file: ${maps}/depot.yaml}
start: [2, 2]
goal: [12, 2]
time_limit_s: 90
people:
  - {start: [8, 2.6], behaviour: stand, looks_at_robot: true}
  - {start: [14, 1.5], behaviour: social_force, waypoints: [[4, 1.5]], speed_mps: 0.5}
")
execute_process(COMMAND ${PROGRAM} --scenario ${OUT_DIR}/scenarios/depot_people.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "scenario depot_people" named)
string(REGEX MATCH "1/2 +yes" row "${out}")
if(NOT rc EQUAL 0 OR named EQUAL -1 OR row STREQUAL "")
  message(FATAL_ERROR "the depot scenario with people failed (${rc}):\n${out}\n${err}")
endif()
file(WRITE ${OUT_DIR}/scenarios/broken.yaml "map: {file: ${maps}/depot.yaml}\nstart: [2, 2]\ngoal: [12, 2]\npeople:\n  - {start: [8, 2], behaviour: sprint}\n")
expect_refusal("a broken scenario file" "broken.yaml:5: people[0].behaviour: 'sprint' is not one of"
               --scenario ${OUT_DIR}/scenarios/broken.yaml)
expect_refusal("an unknown scenario" "unknown scenario 'mall'" --scenario mall)
