#pragma once
// The gaze stage's face finder, as the configuration names it, for the programs that run the
// loop: null for head_box (the stage needs none), the loaded detector for blazeface or haar, or
// the reason it cannot be had (a build without OpenCV, a model that will not load).
#include <memory>

#include "socnav/firmware/config.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/perception/head_gaze.hpp"

namespace socnav::app {

hal::Result<std::unique_ptr<perception::FaceFinder>> make_face_finder(
    const firmware::PerceptionConfig& perception);

}  // namespace socnav::app
