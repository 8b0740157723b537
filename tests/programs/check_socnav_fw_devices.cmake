# socnav_fw names each configured device this build cannot open and exits non-zero instead of
# pretending to run; a lidar that does not answer is named too. Every address is 127.0.0.1: the
# robot's own configuration (firmware/config/robot.yaml) names the real lidar and is never run
# here. Also: a broken configuration, the simulated devices and a missing map are refused by name.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/fw_devices)
file(MAKE_DIRECTORY ${dir})
function(expect_refusal what config rc_wanted)
  file(WRITE ${dir}/${what}.yaml "${config}")
  execute_process(COMMAND ${PROGRAM} --config ${dir}/${what}.yaml --cycles 5
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL ${rc_wanted})
    message(FATAL_ERROR "${what}: exit ${rc}, not ${rc_wanted}:\n${out}\n${err}")
  endif()
  foreach(expected ${ARGN})
    string(FIND "${err}" "${expected}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: socnav_fw did not say '${expected}':\n${err}")
    endif()
  endforeach()
endfunction()

set(map "map:\n  yaml: ${MAP}\n  initial_pose: {x_m: 2.0, y_m: 2.0}\n")
expect_refusal(unbuilt_drivers
  "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: openni2}\n  base: {driver: canopen}\n${map}"
  3 "camera: driver 'openni2'")
# A CAN interface that is not there (or a kernel without SocketCAN, as on this build machine).
expect_refusal(no_can_bus
  "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: none}\n  base: {driver: canopen, can_interface: vcan9}\n${map}command:\n  port: 0\n"
  3 "base: driver 'canopen' on vcan9:")
expect_refusal(silent_lidar
  "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: none}\n  base: {driver: none}\n${map}command:\n  port: 0\n"
  3 "lidar: driver 'hokuyo_scip' at 127.0.0.1:9")
expect_refusal(sim_devices
  "devices:\n  lidar: {driver: sim}\n  camera: {driver: sim}\n  base: {driver: sim}\n"
  2 "socnav_sim --realtime")
expect_refusal(no_map
  "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: none}\n  base: {driver: none}\n"
  2 "map.yaml")
expect_refusal(start_in_a_wall
  "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: none}\n  base: {driver: none}\nmap:\n  yaml: ${MAP}\n  initial_pose: {x_m: 0.1, y_m: 0.1}\ncommand:\n  port: 0\n"
  2 "map.initial_pose")
expect_refusal(open_channel_without_secret
  "command:\n  address: \"0.0.0.0\"\n"
  2 "command.secret")
expect_refusal(bad_config "loop:\n  period_us: 99\n" 2 "bad_config.yaml:2: loop.period_us")
# The camera path's finders are checked before any device is touched: a face model that is not
# there, a YOLO search with no network, and the simulator's stand-in are configuration errors.
set(vision_devices "devices:\n  lidar: {driver: hokuyo_scip, host: \"127.0.0.1\", port: 9}\n  camera: {driver: openni2}\n  base: {driver: none}\n${map}")
expect_refusal(missing_face_model
  "perception:\n  camera_people: vision\n  gaze: {face_finder: blazeface, face_model: /nonexistent/face.onnx}\n${vision_devices}"
  2 "perception.gaze.face_finder")
expect_refusal(yolo_without_network
  "perception:\n  camera_people: vision\n  people_search: {finder: yolo}\n${vision_devices}"
  2 "people_search.yolo_model")
expect_refusal(camera_model_on_the_robot
  "perception:\n  camera_people: vision\n  people_search: {finder: camera_model}\n${vision_devices}"
  2 "perception.people_search.finder" "socnav_sim")
