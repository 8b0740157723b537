# Cross build for 32-bit ARM hard-float Linux (Jetson TK1) with g++-arm-linux-gnueabihf.
set(CMAKE_SYSTEM_PROCESSOR arm)
set(SOCNAV_TARGET_TRIPLE arm-linux-gnueabihf)
set(SOCNAV_QEMU_NAME qemu-arm-static)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/linux-cross.cmake)
