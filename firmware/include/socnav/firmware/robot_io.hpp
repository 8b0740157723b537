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

namespace socnav::firmware {

struct RobotIo {
  hal::Lidar* lidar = nullptr;
  hal::RgbdCamera* camera = nullptr;      // optional: people are then tracked by laser alone
  hal::PeopleDetector* people = nullptr;  // optional: the camera path's people and their gaze
  hal::Base* base = nullptr;
  const hal::Clock* world_clock = nullptr;   // the robot's time: monotonic, or virtual in sim
  const hal::Clock* timing_clock = nullptr;  // always the real monotonic clock
  hal::CommandLink* command = nullptr;       // optional: the operator's channel
  // Optional: the gaze stage's face finder (BlazeFace on the robot); without one the head box
  // from depth stands for the face. A finder that allocates or takes milliseconds is run on the
  // gaze worker's own thread; in virtual time (simulation) it runs inline, for repeatable runs.
  perception::FaceFinder* face_finder = nullptr;
  bool face_finder_on_thread = false;

  bool complete() const {
    return lidar != nullptr && base != nullptr && world_clock != nullptr && timing_clock != nullptr;
  }
};

}  // namespace socnav::firmware
