#pragma once
// The devices the firmware runs with: real drivers on the robot, the simulated world on a host.
// firmware/ is the one place that picks them.
#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/command_link.hpp"
#include "socnav/hal/lidar.hpp"
#include "socnav/hal/people_detector.hpp"
#include "socnav/hal/rgbd_camera.hpp"
#include "socnav/perception/head_gaze.hpp"
#include "socnav/perception/image_person_finder.hpp"

namespace socnav::firmware {

struct RobotIo {
  hal::Lidar* lidar = nullptr;
  hal::RgbdCamera* camera = nullptr;      // optional: people are then tracked by laser alone
  hal::PeopleDetector* people = nullptr;  // optional: the camera path's people and their gaze
  hal::Base* base = nullptr;
  const hal::Clock* world_clock = nullptr;   // the robot's time: monotonic, or virtual in sim
  const hal::Clock* timing_clock = nullptr;  // always the real monotonic clock
  hal::CommandLink* command = nullptr;       // optional: the operator's channel
  // Optional: the camera path's learned finders. Faces (BlazeFace on the robot): without one the
  // head box from depth stands for the face. People by their look (HOG or YOLO), searched over
  // the frame in slices: without one the camera confirms the laser's people only. Finders that
  // allocate or take milliseconds run on the camera worker's own thread; in virtual time
  // (simulation) inline, for repeatable runs.
  perception::FaceFinder* face_finder = nullptr;
  perception::ImagePersonFinder* image_people = nullptr;
  bool camera_work_on_thread = false;

  bool complete() const {
    return lidar != nullptr && base != nullptr && world_clock != nullptr && timing_clock != nullptr;
  }
};

}  // namespace socnav::firmware
