# Shared body of the cross toolchain files: Debian's cross compiler for SOCNAV_TARGET_TRIPLE, and
# qemu-user (SOCNAV_QEMU_NAME) as the emulator ctest runs the unit tests under. The target's C
# library and yaml-cpp come from Debian multiarch (toolchain/install-deps.sh --cross), so qemu runs
# the target's own dynamic loader from / without a -L prefix.
set(CMAKE_SYSTEM_NAME Linux)

set(CMAKE_C_COMPILER ${SOCNAV_TARGET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SOCNAV_TARGET_TRIPLE}-g++)

set(CMAKE_FIND_ROOT_PATH /usr/${SOCNAV_TARGET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

find_program(SOCNAV_QEMU ${SOCNAV_QEMU_NAME})
if(SOCNAV_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SOCNAV_QEMU})
endif()
