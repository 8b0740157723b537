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

hal::Result<std::unique_ptr<perception::FaceFinder>> make_face_finder(
    const firmware::PerceptionConfig& perception);

hal::Result<std::unique_ptr<perception::ImagePersonFinder>> make_people_finder(
    const firmware::PerceptionConfig& perception);

}  // namespace socnav::app
