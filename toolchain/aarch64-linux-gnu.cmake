# Cross build for aarch64 Linux with Debian's cross compiler (g++-aarch64-linux-gnu).
# Unit tests run under qemu-user through CMAKE_CROSSCOMPILING_EMULATOR; the target's C library
# and yaml-cpp come from Debian multiarch (see toolchain/install-deps.sh --cross), so the
# emulator runs the target's own dynamic loader from / without a -L prefix.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(SOCNAV_TARGET_TRIPLE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

find_program(SOCNAV_QEMU qemu-aarch64-static)
if(SOCNAV_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SOCNAV_QEMU})
endif()
