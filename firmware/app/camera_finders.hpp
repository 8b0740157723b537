#pragma once
// The camera path's learned finders, as the configuration names them, for the programs that run
// the loop: the face finder (null for head_box) and the search for people by their look (null for
// none), loaded, or the reason they cannot be had (a build without OpenCV, a model that will not
// load). camera_model is the simulator's own and is made there.
#include <memory>

#include "socnav/firmware/config.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/perception/head_gaze.hpp"
#include "socnav/perception/image_person_finder.hpp"

namespace socnav::app {

struct CameraFinders {
  std::unique_ptr<perception::FaceFinder> faces;
  std::unique_ptr<perception::ImagePersonFinder> people;
};

// Both finders, or an error that names the configuration key whose finder could not be had.
hal::Result<CameraFinders> make_camera_finders(const firmware::PerceptionConfig& perception);

}  // namespace socnav::app
