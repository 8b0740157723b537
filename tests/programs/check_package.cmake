# The Debian package as a robot PC installs it: cpack builds it from this tree's build, and it
# holds socnav_fw, socnav_ctl, the configurations (as conffiles) and the systemd unit, whose
# service restarts on failure and carries the real-time limits.
execute_process(COMMAND ${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -B ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB debs ${OUT}/socnav_*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one package in ${OUT}, found: ${debs}")
endif()
execute_process(COMMAND dpkg-deb -c ${debs} OUTPUT_VARIABLE contents RESULT_VARIABLE rc)
foreach(path ./usr/bin/socnav_fw ./usr/bin/socnav_ctl ./etc/socnav/robot.yaml
             ./lib/systemd/system/socnav.service)
  string(FIND "${contents}" "${path}" at)
  if(rc OR at EQUAL -1)
    message(FATAL_ERROR "the package lacks ${path}:\n${contents}")
  endif()
endforeach()
execute_process(COMMAND dpkg-deb --ctrl-tarfile ${debs} COMMAND tar -xO ./conffiles
                OUTPUT_VARIABLE conffiles)
string(FIND "${conffiles}" "/etc/socnav/robot.yaml" at)
if(at EQUAL -1)
  message(FATAL_ERROR "robot.yaml is not a conffile: '${conffiles}'")
endif()
execute_process(COMMAND dpkg-deb --fsys-tarfile ${debs} COMMAND tar -xO ./lib/systemd/system/socnav.service
                OUTPUT_VARIABLE unit)
foreach(line "Restart=on-failure" "LimitRTPRIO=" "LimitMEMLOCK=infinity" "KillSignal=SIGTERM"
             "ExecStart=/usr/bin/socnav_fw --config /etc/socnav/robot.yaml")
  string(FIND "${unit}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the unit lacks '${line}':\n${unit}")
  endif()
endforeach()
message(STATUS "${debs}")
