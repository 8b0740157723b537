# map_routes drives random pairs on real SLAM maps and exits 0 only when every pair was reached
# without a wall contact: three pairs each on the Willow Garage office (doorways) and the depot.
# A map with no pair far enough from its walls (the TurtleBot3 sandbox's 1 m) says so and exits 1;
# a map that cannot be read exits 2.
function(run_routes what rc_wanted expected)
  execute_process(COMMAND ${PROGRAM} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT rc EQUAL ${rc_wanted})
    message(FATAL_ERROR "${what}: exit ${rc}, not ${rc_wanted}:\n${out}\n${err}")
  endif()
  string(FIND "${out}${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: map_routes did not say '${expected}':\n${out}\n${err}")
  endif()
endfunction()

set(maps ${SOURCE_DIR}/tests/data/maps)
run_routes(willow_and_depot 0 "reached 6/6, wall contacts 0"
           --pairs 3 --maps ${maps}/willow-2010-02-18-0.10.yaml,${maps}/depot.yaml)
run_routes(sandbox 1 "only 0 pairs found" --pairs 3 --maps ${maps}/tb3_sandbox.yaml)
run_routes(missing_map 2 "missing.yaml" --maps ${maps}/missing.yaml)
