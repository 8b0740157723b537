# Cross build for 64-bit ARM Linux (Jetson Nano / Xavier / Orin) with g++-aarch64-linux-gnu.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(SOCNAV_TARGET_TRIPLE aarch64-linux-gnu)
set(SOCNAV_QEMU_NAME qemu-aarch64-static)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/linux-cross.cmake)
