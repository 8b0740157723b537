#pragma once
// The simulated camera's model standing in for the person detector, through the detector's own
// interface. HOG finds no one in the rendered frames (their people are a coloured cylinder under a
// head, not the edges of a body it learnt), so in simulation the boxes of the people the camera
// model sees come from where they stand: the box a 1.70 m person 0.5 m wide makes at that bearing
// and range. Only positions pass: never anyone's gaze or awareness, which the loop still judges
// from pixels. The people are the camera's latest rendered frame's.
#include "socnav/hal/sim/sim_camera.hpp"
#include "socnav/perception/image_person_finder.hpp"

namespace socnav::firmware {

class CameraModelPersonFinder final : public perception::ImagePersonFinder {
 public:
  explicit CameraModelPersonFinder(const hal::sim::SimCamera& camera) : camera_(camera) {}
  // The optical centre above the floor, as the firmware's robot.camera_height_m has it.
  void set_camera_height_m(double height_m) { camera_height_m_ = height_m; }
  bool find(const hal::RgbdFrame& frame, const perception::PixelRect& region,
            perception::ImagePeople& out) override;
  const char* name() const override { return "camera_model"; }

 private:
  const hal::sim::SimCamera& camera_;
  double camera_height_m_ = 1.0;
};

}  // namespace socnav::firmware
