#pragma once
// The host-side HAL stub: a deterministic simulated world behind the same interfaces as the
// robot's drivers (our SITL). The executive steps it between cycles on a virtual clock.
//
// A SimWorld is large (map and camera frame buffers are inline): give it static storage.
#include <cstdint>
#include <span>

#include "socnav/hal/sim/base_actuator.hpp"
#include "socnav/hal/sim/odometry_drift.hpp"
#include "socnav/hal/sim/replay_source.hpp"
#include "socnav/hal/sim/scenario.hpp"
#include "socnav/hal/sim/sim_base.hpp"
#include "socnav/hal/sim/sim_camera.hpp"
#include "socnav/hal/sim/sim_lidar.hpp"
#include "socnav/hal/sim/sim_map.hpp"
#include "socnav/hal/sim/sim_person.hpp"
#include "socnav/hal/sim/sim_robot.hpp"
#include "socnav/hal/sim/virtual_clock.hpp"

namespace socnav::hal::sim {

struct WorldSettings {
  RobotLimits robot;
  LidarModel lidar;
  CameraModel camera;
  bool render_camera_images = false;  // the people list is always produced
  TimeNs physics_step_ns = 5 * kNsPerMs;
  TimeNs base_command_timeout_ns = 150 * kNsPerMs;
  double goal_tolerance_m = 0.375;  // half a planning cell
  // The eye contact after which a person is aware of the robot (the paper's epsilon).
  double aware_after_s = 5.0;
  // How the base's odometry strays from the truth (the direct base and the CANopen drives).
  OdometryDrift odometry_drift;
};

struct WorldStats {
  std::uint32_t wall_contacts = 0;      // physics steps in which the robot was stopped by a wall
  std::uint32_t person_collisions = 0;  // distinct contacts between the robot and a person
  // Of those, the ones the robot drove into (it was moving towards the person as the contact
  // began); the rest are people walking into a robot that stood or turned on the spot.
  std::uint32_t person_collisions_driven = 0;
  bool reached_goal = false;
  TimeNs goal_time_ns = 0;
  double min_person_distance_m = 1e9;  // closest approach, centre to centre
};

class SimWorld {
 public:
  SimWorld() : base_(robot_, clock_) {}
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  Status load(const Scenario& scenario, const WorldSettings& settings, std::uint64_t seed);
  // Where the scenario's recorded people (WalkMode::kReplay) come from; it must outlive the
  // runs. Without one they are out of the world.
  void set_replay(const ReplaySource* source) { replay_ = source; }
  // Drives that move the robot in the SimBase's place (nullptr: the SimBase).
  void set_actuator(BaseActuator* actuator) { actuator_ = actuator; }
  // Advances time by dt: robot, people and sensors, in physics steps.
  void step(TimeNs dt_ns);

  Clock& clock() { return clock_; }
  SimLidar& lidar() { return lidar_; }
  SimCamera& camera() { return camera_; }
  SimBase& base() { return base_; }
  const SimBase& base() const { return base_; }

  const SimMap& map() const { return map_; }
  const SimRobot& robot() const { return robot_; }
  std::span<const SimPerson> people() const { return people_.span(); }
  const Scenario& scenario() const { return scenario_; }
  const WorldStats& stats() const { return stats_; }
  TimeNs now_ns() const { return clock_.now_ns(); }
  const WorldSettings& settings() const { return settings_; }
  // The wheels' slip for drives that move the robot in the SimBase's place (reseeded per run).
  Random& slip_random() { return slip_; }

 private:
  void step_physics(TimeNs dt_ns);
  void move_robot(TimeNs dt_ns);
  // An aware person who would step nearer a robot standing still walks round it instead.
  void step_round(SimPerson& person, Point2 from, Point2 wanted, const RobotPose& robot,
                  TimeNs dt_ns);
  void render_due_sensors(TimeNs from_ns, TimeNs to_ns);
  // Each recorded person where the recording has them at the world's time `t_ns`.
  void place_replayed(TimeNs t_ns, TimeNs dt_ns);
  // The people's eye contact with the camera's latest frame, over `dt_ns`.
  void integrate_eye_contact(TimeNs dt_ns);

  VirtualClock clock_;
  SimMap map_;
  SimRobot robot_;
  StaticVector<SimPerson, Scenario::kMaxPeople> people_;
  SimLidar lidar_;
  SimCamera camera_;
  SimBase base_;
  Scenario scenario_;
  WorldSettings settings_;
  Random slip_{1};
  WorldStats stats_;
  std::uint32_t touching_mask_ = 0;  // people in contact with the robot in the last step
  StaticVector<WalkerBody, Scenario::kMaxPeople> others_;  // a step's other walkers
  const ReplaySource* replay_ = nullptr;
  BaseActuator* actuator_ = nullptr;
};

}  // namespace socnav::hal::sim
