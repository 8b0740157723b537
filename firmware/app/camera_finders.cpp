#include "camera_finders.hpp"

#if SOCNAV_HAS_OPENCV
#include "socnav/perception/vision/blazeface_detector.hpp"
#include "socnav/perception/vision/detector_face_finder.hpp"
#include "socnav/perception/vision/detector_person_finder.hpp"
#include "socnav/perception/vision/haar_face_detector.hpp"
#include "socnav/perception/vision/yolo_person_detector.hpp"
#endif

namespace socnav::app {

using firmware::FaceFinderKind;
using firmware::PeopleFinderKind;

namespace {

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
                          "%s needs a build with OpenCV (SOCNAV_WITH_OPENCV); set it to "
                          "head_box",
                          firmware::name_of(p.face_finder).data());
#endif
}

hal::Result<std::unique_ptr<perception::ImagePersonFinder>> make_people_finder(
    const firmware::PerceptionConfig& p) {
  if (p.people_finder == PeopleFinderKind::kNone) {
    return std::unique_ptr<perception::ImagePersonFinder>();
  }
  if (p.people_finder == PeopleFinderKind::kCameraModel) {
    return hal::Error::make(hal::ErrorCode::kUnavailable,
                            "camera_model is the simulator's stand-in (socnav_sim); on the "
                            "robot use hog or yolo");
  }
#if SOCNAV_HAS_OPENCV
  namespace vision = perception::vision;
  std::unique_ptr<vision::PersonDetector> detector;
  if (p.people_finder == PeopleFinderKind::kHog) {
    detector = std::make_unique<vision::HogPersonDetector>();
  } else {
    vision::YoloConfig yolo;
    yolo.model = p.yolo_model.c_str();
    yolo.weights = p.yolo_weights.c_str();
    auto loaded = vision::YoloPersonDetector::load(yolo);
    if (!loaded) return loaded.error();
    detector = std::move(loaded.value());
  }
  return std::unique_ptr<perception::ImagePersonFinder>(
      std::make_unique<vision::DetectorPersonFinder>(std::move(detector)));
#else
  return hal::Error::make(hal::ErrorCode::kUnavailable,
                          "%s needs a build with OpenCV (SOCNAV_WITH_OPENCV); set it to "
                          "none",
                          firmware::name_of(p.people_finder).data());
#endif
}

}  // namespace

hal::Result<CameraFinders> make_camera_finders(const firmware::PerceptionConfig& perception) {
  CameraFinders finders;
  auto faces = make_face_finder(perception);
  if (!faces) {
    return hal::Error::make(faces.error().code, "perception.gaze.face_finder: %s",
                            faces.error().message.c_str());
  }
  auto people = make_people_finder(perception);
  if (!people) {
    return hal::Error::make(people.error().code, "perception.people_search.finder: %s",
                            people.error().message.c_str());
  }
  finders.faces = std::move(faces.value());
  finders.people = std::move(people.value());
  return finders;
}

}  // namespace socnav::app
