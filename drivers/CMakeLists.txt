# socnav::drivers: one folder per device, each implementing a hal interface over the real
# protocol (Hokuyo SCIP 2.0 over TCP, Xtion over OpenNI2, CANopen base over SocketCAN).
# No driver is built yet: socnav_fw names the device it cannot open and exits non-zero.
add_library(socnav_drivers INTERFACE)
add_library(socnav::drivers ALIAS socnav_drivers)
target_link_libraries(socnav_drivers INTERFACE socnav::hal)
