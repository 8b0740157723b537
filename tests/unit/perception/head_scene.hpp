#pragma once
// A simulated camera's frame of two people facing it, one looking at it and one not, for the tests
// of the camera path on rendered pixels.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string_view>

#include "socnav/hal/sim/sim_camera.hpp"
#include "socnav/hal/sim/sim_map.hpp"
#include "socnav/perception/depth_person_finder.hpp"
#include "socnav/perception/head_gaze.hpp"

namespace socnav::perception::test {

namespace sim = hal::sim;

// An empty room 10 m deep: the camera at (0.5, 2.5) looks along +x.
inline constexpr std::string_view kRoom[] = {"..........", "..........", "..........", "..........",
                                             ".........."};

struct Scene {
  sim::SimMap map;
  std::unique_ptr<sim::SimCamera> camera = std::make_unique<sim::SimCamera>();
  std::array<sim::SimPerson, 2> people;
  static constexpr sim::RobotPose kRobot{0.5, 2.5, 0.0};

  // A person who looks at the robot on its right, one who does not on its left, facing it.
  Scene(double distance_m, double apart_m = 0.6) {
    EXPECT_TRUE(map.assign_ascii(kRoom, 1.0, 0.0, 0.0));
    camera->reset(sim::CameraModel{}, 1);
    sim::PersonSpec looker;
    looker.start = {kRobot.x_m + distance_m, kRobot.y_m - 0.5 * apart_m};
    looker.looks_at_robot = true;
    people[0].reset(0, looker, 1);
    sim::PersonSpec other;
    other.start = {kRobot.x_m + distance_m, kRobot.y_m + 0.5 * apart_m};
    // Walking towards the robot: the face turned to the camera, the eyes elsewhere.
    other.mode = sim::WalkMode::kWaypoints;
    (void)other.waypoints.try_push_back({kRobot.x_m, kRobot.y_m + 0.5 * apart_m});
    people[1].reset(1, other, 2);
    people[1].move_to(other.start, hal::ms_to_ns(100));  // heading set by a step towards the robot
    people[1].move_to({other.start.x_m - 0.05, other.start.y_m}, hal::ms_to_ns(100));
    camera->render(map, people, kRobot, 0, true);
  }
  PersonProbe probe(std::size_t i) const {
    const sim::Point2 p = people[i].position();
    return {static_cast<float>(std::atan2(p.y_m - kRobot.y_m, p.x_m - kRobot.x_m)),
            static_cast<float>(std::hypot(p.x_m - kRobot.x_m, p.y_m - kRobot.y_m))};
  }
};

// p_gaze of the two people at `distance_m`, from the rendered pixels, with the head box as the
// face or with `face_finder`'s faces.
inline std::array<double, 2> p_gaze_at(double distance_m, FaceFinder* face_finder = nullptr) {
  Scene scene(distance_m);
  const std::array<PersonProbe, 2> probes{scene.probe(0), scene.probe(1)};
  DepthPersonFinder finder;
  DepthPersonFinder::Boxes boxes;
  finder.find(scene.camera->latest(), 1.0f, probes, boxes);
  std::array<FaceGaze, 2> gaze{};
  auto head_gaze = std::make_unique<HeadGaze>(CentreRectangle{}, face_finder);
  head_gaze->estimate(scene.camera->latest(), boxes.span(), gaze);
  std::array<double, 2> p{-1.0, -1.0};
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // A head the image cuts is not judged.
    p[boxes[i].probe] = boxes[i].head.empty() ? -1.0 : gaze[i].p_gaze;
  }
  return p;
}

}  // namespace socnav::perception::test
