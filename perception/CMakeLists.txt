# socnav::perception: laser leg detection, camera person detection, fusion, multi-person Kalman
# tracking, gaze and the awareness integrator. May include hal/, Eigen and (vision parts, behind
# SOCNAV_WITH_OPENCV) OpenCV. The eye-centre search and the gaze rule need no OpenCV: they run
# on every target.
socnav_add_library(perception
  src/awareness.cpp
  src/depth_median.cpp
  src/depth_person_finder.cpp
  src/blazeface_decoder.cpp
  src/eye_centre.cpp
  src/eye_opening.cpp
  src/face_gaze.cpp
  src/gaze_rule.cpp
  src/grey_image.cpp
  src/camera_worker.cpp
  src/head_gaze.cpp
  src/leg_classifier.cpp
  src/leg_classifier_model.cpp
  src/segment_features.cpp
  src/sliced_person_search.cpp
  src/yolo_decoder.cpp
  src/free_space_grid.cpp
  src/laser_people.cpp
  src/pose2.cpp
  src/leg_detector.cpp
  src/measurement_fusion.cpp
  src/person_tracker.cpp)
target_link_libraries(socnav_perception PUBLIC socnav::hal Eigen3::Eigen)

# socnav::perception_eval: CLEAR MOT scoring (Bernardin & Stiefelhagen 2008) of tracks against
# annotated people, for laser_eval, trajectory_eval and the tests; the eye-centre accuracy measure
# and the synthetic faces it is scored on. Not in the loop.
add_subdirectory(eval)

if(SOCNAV_WITH_OPENCV)
  add_subdirectory(vision)
endif()
