# socnav::drivers: one folder per device, each implementing a hal interface over the real
# protocol: the Hokuyo SCIP 2.0 client over TCP (drivers/hokuyo/), the operator's command channel
# over UDP (drivers/udp/), and the HSR-class base as a CANopen master of three CiA 402 drives over
# SocketCAN (drivers/base/). The Xtion (OpenNI2) builds behind its option (drivers/xtion/).
socnav_add_library(drivers
  base/src/can_port.cpp
  base/src/canopen_base.cpp
  base/src/canopen_frames.cpp
  base/src/caster_odometry.cpp
  base/src/cia402.cpp
  base/src/drive_pdo.cpp
  base/src/heartbeat_monitor.cpp
  base/src/sdo_sequence.cpp
  base/src/twin_caster.cpp
  hokuyo/src/reply_framer.cpp
  hokuyo/src/scip_reply.cpp
  hokuyo/src/scip_scan.cpp
  hokuyo/src/hokuyo_lidar.cpp
  hokuyo/src/sensor_clock.cpp
  hokuyo/src/sensor_info.cpp
  hokuyo/src/tcp_client.cpp
  net/src/ipv4.cpp
  udp/src/udp_command_link.cpp)
target_include_directories(socnav_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/base/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/hokuyo/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/net/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/udp/include)
target_link_libraries(socnav_drivers PUBLIC socnav::hal)

# The SCIP 2.0 sensor emulator, beside the driver and outside its library (drivers/hokuyo/emulator).
add_subdirectory(hokuyo/emulator)
# The base's simulated drives, beside the master and outside its library (drivers/base/sim).
add_subdirectory(base/sim)

# The Xtion's frame copy on every target; its OpenNI2 driver behind the option.
add_subdirectory(xtion)
