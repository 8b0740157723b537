# laser_eval scores as the benchmark's scorer does, on tests/data/laser_eval: two people stand
# before a wall, one annotated in 9 of the 11 scans of the annotated span (at -30 deg), one never
# (at +40 deg). In the annotated sector: the annotated person matched every time, and the two
# scans of the span where nobody was annotated count their track as false positives (MOTA
# 1 - 2/9). Over the whole view the unannotated person adds a false positive in each of the 11
# frames. The classifier is left out (--leg-probability 0) so that the figures are the scorer's.
set(args --scans ${DATA}/scans.txt --truth ${DATA}/ground_truth_people.csv --odom none --leg-probability 0)

function(expect out what)
  string(FIND "${out}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "laser_eval: expected '${what}' in:\n${out}")
  endif()
endfunction()

execute_process(COMMAND ${PROGRAM} ${args} --min-angle -80 --max-angle 12
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "laser_eval failed (${rc}):\n${out}${err}")
endif()
expect("${out}" "11 frames (the scans of the annotated span), 9 people-instants")
expect("${out}" "MOTA 77.8 %")
expect("${out}" "misses 0  false positives 2  id switches 0")

execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("${out}" "misses 0  false positives 13  id switches 0")

execute_process(COMMAND ${PROGRAM} ${args} --min-angle abc RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "laser_eval accepted --min-angle abc")
endif()
expect("${err}" "--min-angle 'abc'")

# A scan file cut off mid-line is damaged: laser_eval says so and scores nothing, rather than
# scoring the annotations after the cut against tracks that saw no scan there.
file(READ ${DATA}/scans.txt scans)
string(LENGTH "${scans}" length)
math(EXPR cut "${length} * 2 / 3")
string(SUBSTRING "${scans}" 0 ${cut} cut_scans)
get_filename_component(work ${OUT} ABSOLUTE)
file(MAKE_DIRECTORY ${work})
file(WRITE ${work}/scans.txt "${cut_scans}")
execute_process(COMMAND ${PROGRAM} --scans ${work}/scans.txt --truth ${DATA}/ground_truth_people.csv
                        --odom none --leg-probability 0
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "laser_eval scored a cut scan file:\n${out}")
endif()
expect("${err}" "not scoring")
string(FIND "${out}" "MOTA" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "laser_eval printed a MOTA for a cut file:\n${out}")
endif()
