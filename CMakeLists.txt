cmake_minimum_required(VERSION 3.22)
project(socnav VERSION 0.1.0 LANGUAGES C CXX)

# socnav: social-navigation controller firmware. One library target per folder (see README.md);
# the core (hal, drivers, planner, perception, firmware) builds with Eigen alone so that it
# cross-compiles; OpenCV and OpenNI2 parts sit behind the options below.

option(SOCNAV_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(SOCNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs (host only)" ON)
option(SOCNAV_WITH_OPENCV "Build the camera vision stages that need OpenCV" OFF)
option(SOCNAV_WITH_OPENNI2 "Build the Xtion driver that needs OpenNI2" OFF)
# UBSan's vptr check needs RTTI, so the sanitizer preset turns this off.
option(SOCNAV_NO_RTTI "Build the loop libraries without RTTI" ON)
option(SOCNAV_WERROR "Treat warnings as errors in the project's own code" ON)
# The libFuzzer targets (tests/fuzz), for the `fuzz` preset's clang build.
option(SOCNAV_FUZZ "Build the libFuzzer targets (clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SOCNAV_CCACHE ccache)
if(SOCNAV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # The tests' precompiled header is cached only with these sloppinesses (ccache's manual,
  # "Precompiled headers"); without them ccache compiles every test source uncached.
  set(socnav_ccache ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${SOCNAV_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${socnav_ccache})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${socnav_ccache})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(toolchain/cmake/dependencies.cmake)
include(toolchain/cmake/warnings.cmake)

add_subdirectory(hal)
add_subdirectory(drivers)
add_subdirectory(perception)
add_subdirectory(planner)
add_subdirectory(firmware)
include(toolchain/cmake/packaging.cmake)

if(SOCNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SOCNAV_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
