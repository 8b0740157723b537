# socnav::scip_emulator: a SCIP 2.0 sensor (UST-20LX) serving scans over loopback TCP, with the
# faults a real sensor shows. The tests, socnav_sim's SCIP link and the scip_emulator tool run
# the real driver against it; socnav_fw does not link it.
socnav_add_library(scip_emulator src/scip_emulator.cpp)
target_link_libraries(socnav_scip_emulator PUBLIC socnav::drivers)
