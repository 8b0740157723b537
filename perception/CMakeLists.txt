# socnav::perception: laser leg detection, camera person detection, fusion, multi-person Kalman
# tracking, gaze and the awareness integrator. May include hal/, Eigen and (vision parts, behind
# SOCNAV_WITH_OPENCV) OpenCV.
add_library(socnav_perception INTERFACE)
add_library(socnav::perception ALIAS socnav_perception)
target_link_libraries(socnav_perception INTERFACE socnav::hal)
