# socnav::perception_vision: the camera stages that need OpenCV (SOCNAV_WITH_OPENCV): face
# detection (BlazeFace through cv::dnn, or a Haar cascade) and person detection (HOG, or YOLO
# when the user gives a model). The sources that call OpenCV are built with exceptions and RTTI,
# as OpenCV needs, and turn every cv::Exception into an error value.
socnav_add_library(perception_vision
  src/blazeface_detector.cpp
  src/detector_face_finder.cpp
  src/detector_person_finder.cpp
  src/face_detector.cpp
  src/frame_image.cpp
  src/haar_face_detector.cpp
  src/hog_person_detector.cpp
  src/tiled_face_search.cpp
  src/yolo_person_detector.cpp)
target_link_libraries(socnav_perception_vision PUBLIC socnav::perception ${OpenCV_LIBS})
target_include_directories(socnav_perception_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
set_source_files_properties(src/blazeface_detector.cpp src/detector_face_finder.cpp
                            src/detector_person_finder.cpp src/frame_image.cpp
                            src/face_detector.cpp src/haar_face_detector.cpp
                            src/hog_person_detector.cpp src/yolo_person_detector.cpp
                            PROPERTIES COMPILE_OPTIONS "-fexceptions;-frtti")
