#include "face_finder_setup.hpp"

#if SOCNAV_HAS_OPENCV
#include "socnav/perception/vision/blazeface_detector.hpp"
#include "socnav/perception/vision/detector_face_finder.hpp"
#include "socnav/perception/vision/haar_face_detector.hpp"
#endif

namespace socnav::app {

using firmware::FaceFinderKind;

hal::Result<std::unique_ptr<perception::FaceFinder>> make_face_finder(
    const firmware::PerceptionConfig& p) {
  if (p.face_finder == FaceFinderKind::kHeadBox) {
    return std::unique_ptr<perception::FaceFinder>();
  }
#if SOCNAV_HAS_OPENCV
  namespace vision = perception::vision;
  std::unique_ptr<vision::FaceDetector> detector;
  if (p.face_finder == FaceFinderKind::kBlazeFace) {
    const char* model =
        p.face_model.empty() ? vision::kDefaultBlazeFaceModel : p.face_model.c_str();
    auto loaded = vision::BlazeFaceDetector::load(model);
    if (!loaded) return loaded.error();
    detector = std::move(loaded.value());
  } else {
    const char* model = p.face_model.empty() ? vision::kDefaultFaceCascade : p.face_model.c_str();
    auto loaded = vision::HaarFaceDetector::load(model);
    if (!loaded) return loaded.error();
    detector = std::move(loaded.value());
  }
  return std::unique_ptr<perception::FaceFinder>(
      std::make_unique<vision::DetectorFaceFinder>(std::move(detector)));
#else
  return hal::Error::make(hal::ErrorCode::kUnavailable,
                          "perception.gaze.face_finder = %s needs a build with OpenCV "
                          "(SOCNAV_WITH_OPENCV); set it to head_box",
                          firmware::name_of(p.face_finder).data());
#endif
}

}  // namespace socnav::app
