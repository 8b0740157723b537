# socnav::base_sim: the base's three CiA 402 drives, simulated as CANopen slaves on one end of a
# CAN port pair, with injected faults. The tests and socnav_sim's CANopen base link drive the
# real master against them; socnav_fw does not link it.
socnav_add_library(base_sim src/simulated_drive.cpp src/simulated_drive_set.cpp)
target_link_libraries(socnav_base_sim PUBLIC socnav::drivers)
