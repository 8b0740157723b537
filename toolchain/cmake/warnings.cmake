# Compile options for the project's own code. Loop code is built without exceptions and RTTI
# (the few translation units that talk to exception-throwing libraries opt back in).
add_library(socnav_build_options INTERFACE)
target_compile_options(socnav_build_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  -Wimplicit-fallthrough -Wcast-align -Wmissing-declarations
  $<$<BOOL:${SOCNAV_WERROR}>:-Werror>
  # GCC notes an ABI change of GCC 7.1 on 32-bit ARM; nothing here crosses that boundary.
  $<$<STREQUAL:${CMAKE_SYSTEM_PROCESSOR},arm>:-Wno-psabi>
  # a * b + c rounded twice on every target: GCC would fuse it into one fmadd on ARM (rounded
  # once) but not on baseline x86-64, and a flight recording made on one would then replay
  # differently on the other from the first tracked person on.
  -ffp-contract=off)
# For the same reason Eigen runs its scalar code everywhere: its NEON kernels fuse multiply-adds
# with intrinsics (vfmaq_f64), which no compiler flag turns off, and its packet reductions sum in
# another order than SSE2's. Only the tracker's 4 x 4 Kalman filter uses it.
target_compile_definitions(socnav_build_options INTERFACE EIGEN_DONT_VECTORIZE)

add_library(socnav_loop_options INTERFACE)
target_compile_options(socnav_loop_options INTERFACE -fno-exceptions
                       $<$<BOOL:${SOCNAV_NO_RTTI}>:-fno-rtti>)
target_link_libraries(socnav_loop_options INTERFACE socnav_build_options)

# socnav_add_library(NAME ...sources): one library per folder, public headers in include/.
function(socnav_add_library name)
  add_library(socnav_${name} STATIC ${ARGN})
  add_library(socnav::${name} ALIAS socnav_${name})
  target_include_directories(socnav_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(socnav_${name} PRIVATE socnav_loop_options)
endfunction()
