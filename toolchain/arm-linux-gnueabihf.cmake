# Cross build for armhf Linux with Debian's cross compiler (g++-arm-linux-gnueabihf).
# Unit tests run under qemu-user through CMAKE_CROSSCOMPILING_EMULATOR; the target's C library
# and yaml-cpp come from Debian multiarch (see toolchain/install-deps.sh --cross), so the
# emulator runs the target's own dynamic loader from / without a -L prefix.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(SOCNAV_TARGET_TRIPLE arm-linux-gnueabihf)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)

set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

find_program(SOCNAV_QEMU qemu-arm-static)
if(SOCNAV_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SOCNAV_QEMU})
endif()
