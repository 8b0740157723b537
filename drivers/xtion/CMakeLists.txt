# socnav::xtion_frames: an OpenNI2 frame's pixels into fixed buffers, by its stride (plain C++,
# every target). socnav::xtion: the Asus Xtion over OpenNI2 (SOCNAV_WITH_OPENNI2), apart from
# socnav::drivers so that the core and the cross builds need no OpenNI2.
socnav_add_library(xtion_frames src/frame_copy.cpp)

if(SOCNAV_WITH_OPENNI2)
  socnav_add_library(xtion src/xtion_camera.cpp)
  target_include_directories(socnav_xtion SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIR})
  target_link_libraries(socnav_xtion PUBLIC socnav::hal socnav::xtion_frames PRIVATE ${OPENNI2_LIBRARY})
  find_package(Threads REQUIRED)
  target_link_libraries(socnav_xtion PRIVATE Threads::Threads)
endif()
