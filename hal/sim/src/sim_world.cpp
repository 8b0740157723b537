#include "socnav/hal/sim/sim_world.hpp"

#include <algorithm>
#include <cmath>

namespace socnav::hal::sim {
namespace {

// How far short of touching the robot an aware person stops.
constexpr double kAwareClearanceM = 0.15;
// How far from the robot's base a wanderer turns away, as from a wall.
constexpr double kWandererClearanceM = 0.10;
// Slower than this the robot is standing, and an aware person walks round it.
constexpr double kStandingRobotMps = 0.02;
// The robot's speed towards a person above which a contact counts as the robot's doing.
constexpr double kDrivenSpeedMps = 0.02;

// Sub-seeds, so that adding a person does not change what the lidar noise draws.
constexpr std::uint64_t kLidarSeedSalt = 0x6C696461;   // "lida"
constexpr std::uint64_t kPersonSeedSalt = 0x70657273;  // "pers"
constexpr std::uint64_t kSlipSeedSalt = 0x736C6970;    // "slip"

// The last multiple of `period` in (from, to], or -1 when there is none.
TimeNs last_tick_in(TimeNs from_ns, TimeNs to_ns, TimeNs period_ns) {
  const TimeNs tick = to_ns / period_ns * period_ns;
  return tick > from_ns ? tick : -1;
}

}  // namespace

Status SimWorld::load(const Scenario& scenario, const WorldSettings& settings, std::uint64_t seed) {
  if (settings.physics_step_ns <= 0 || settings.lidar.period_ns <= 0 ||
      settings.camera.period_ns <= 0) {
    return Error::make(ErrorCode::kInvalidArgument,
                       "sim world: physics step and sensor periods must be positive");
  }
  Status map_status =
      scenario.map_rows.empty()
          ? map_.assign(scenario.map_width, scenario.map_height, scenario.map_resolution_m,
                        scenario.map_origin_x_m, scenario.map_origin_y_m, scenario.map_cells)
          : map_.assign_ascii(scenario.map_rows.span(), scenario.map_resolution_m,
                              scenario.map_origin_x_m, scenario.map_origin_y_m);
  if (!map_status) return map_status;
  if (map_.disc_collides(scenario.robot_start.x_m, scenario.robot_start.y_m,
                         settings.robot.radius_m)) {
    return Error::make(ErrorCode::kInvalidArgument, "scenario '%.*s': the robot starts in a wall",
                       static_cast<int>(scenario.name.size()), scenario.name.data());
  }
  scenario_ = scenario;
  settings_ = settings;
  stats_ = WorldStats{};
  touching_mask_ = 0;
  clock_.reset(0);
  robot_.reset(scenario.robot_start, settings.robot);
  base_.reset(settings.base_command_timeout_ns, settings.odometry_drift, seed ^ kSlipSeedSalt);
  slip_.reseed(seed ^ kSlipSeedSalt);
  lidar_.reset(settings.lidar, seed ^ kLidarSeedSalt);
  camera_.reset(settings.camera, seed * 31 + 7);  // the detector's error, drawn per frame
  people_.clear();
  for (std::size_t k = 0; k < scenario.people.size(); ++k) {
    SimPerson person;
    person.reset(static_cast<std::uint16_t>(k), scenario.people[k],
                 seed ^ (kPersonSeedSalt + 0x9E3779B97F4A7C15ull * (k + 1)),
                 settings.aware_after_s);
    (void)people_.try_push_back(person);  // same capacity as scenario.people
  }
  place_replayed(0, 0);
  // The first scan and frame exist at t = 0, as a sensor that was running before the loop.
  lidar_.render(map_, people_.span(), robot_.pose(), 0);
  camera_.render(map_, people_.span(), robot_.pose(), 0, settings_.render_camera_images);
  return Status::success();
}

void SimWorld::step(TimeNs dt_ns) {
  const TimeNs start_ns = clock_.now_ns();
  const TimeNs end_ns = start_ns + dt_ns;
  while (clock_.now_ns() < end_ns) {
    step_physics(std::min(settings_.physics_step_ns, end_ns - clock_.now_ns()));
  }
  render_due_sensors(start_ns, end_ns);
  integrate_eye_contact(dt_ns);
}

void SimWorld::integrate_eye_contact(TimeNs dt_ns) {
  const double dt_s = ns_to_s(dt_ns);
  for (SimPerson& person : people_) {
    double p_gaze = 0.0;  // out of view
    for (const VisiblePerson& seen : camera_.visible_people()) {
      if (seen.person_id == person.id()) p_gaze = seen.p_gaze;
    }
    person.see_camera(p_gaze, dt_s);
  }
}

void SimWorld::place_replayed(TimeNs t_ns, TimeNs dt_ns) {
  for (SimPerson& person : people_) {
    if (person.mode() != WalkMode::kReplay) continue;
    const PersonSpec& spec = scenario_.people[person.id()];
    Point2 at;
    double head_rad = 0.0;
    std::uint32_t who = 0;
    const bool present =
        replay_ != nullptr &&
        replay_->sample(spec.replay_slot, spec.replay_start_ns + t_ns, who, at, head_rad);
    person.replay(present, who, at, head_rad, dt_ns);
  }
}

void SimWorld::step_physics(TimeNs dt_ns) {
  if (actuator_ != nullptr) {
    actuator_->actuate(clock_.now_ns(), dt_ns, robot_);
  } else {
    base_.apply(clock_.now_ns());
  }
  // Recorded people go where they went, whatever the robot does (as in SocNavBench).
  place_replayed(clock_.now_ns() + dt_ns, dt_ns);
  const RobotPose& robot = robot_.pose();
  const double keep_m = settings_.robot.radius_m + SimPerson::kBodyRadiusM + kAwareClearanceM;
  const Disc clearance{{robot.x_m, robot.y_m}, settings_.robot.radius_m + kWandererClearanceM};
  Surroundings around;
  around.map = &map_;
  around.robot_clearance = &clearance;
  around.robot = {{robot.x_m, robot.y_m},
                  {robot_.world_vx_mps(), robot_.world_vy_mps()},
                  settings_.robot.radius_m};
  for (SimPerson& person : people_) {
    others_.clear();
    for (const SimPerson& other : people_) {
      if (&other != &person && other.present())
        (void)others_.try_push_back({other.position(), other.velocity(), 0.0});
    }
    around.others = others_.span();
    const Point2 before = person.position();
    person.step(dt_ns, around);
    // A person aware of the robot does not walk into it: they stop short and let it pass, as
    // the planner's model expects. The unaware walk on, and so do the recorded.
    if (!person.aware() || person.mode() == WalkMode::kReplay) continue;
    const auto gap = [&](Point2 p) { return std::hypot(p.x_m - robot.x_m, p.y_m - robot.y_m); };
    if (gap(person.position()) >= keep_m || gap(person.position()) >= gap(before)) continue;
    const Point2 wanted = person.position();
    person.hold_at(before);
    // A robot that stands still is not going to pass: they walk round it instead, sideways to
    // it on the side their way leads, as people do round anything standing in a corridor (a
    // social-force walker's own forces take it round).
    if (robot_.speed_mps() < kStandingRobotMps && person.mode() != WalkMode::kSocialForce)
      step_round(person, before, wanted, robot, dt_ns);
  }
  move_robot(dt_ns);
  clock_.advance(dt_ns);
  const RobotPose& pose = robot_.pose();
  if (!stats_.reached_goal &&
      std::hypot(pose.x_m - scenario_.goal.x_m, pose.y_m - scenario_.goal.y_m) <=
          settings_.goal_tolerance_m) {
    stats_.reached_goal = true;
    stats_.goal_time_ns = clock_.now_ns();
  }
}

void SimWorld::step_round(SimPerson& person, Point2 from, Point2 wanted, const RobotPose& robot,
                          TimeNs dt_ns) {
  const double ux = from.x_m - robot.x_m, uy = from.y_m - robot.y_m;
  const double gap = std::hypot(ux, uy);
  const double stride = std::hypot(wanted.x_m - from.x_m, wanted.y_m - from.y_m);
  if (gap <= 0.0 || stride <= 0.0) return;
  // The tangent to the circle round the robot, on the side of the way they wanted to go.
  double tx = -uy / gap, ty = ux / gap;
  if (tx * (wanted.x_m - from.x_m) + ty * (wanted.y_m - from.y_m) < 0.0) {
    tx = -tx;
    ty = -ty;
  }
  const Point2 next{from.x_m + stride * tx, from.y_m + stride * ty};
  if (map_.disc_collides(next.x_m, next.y_m, SimPerson::kBodyRadiusM)) return;  // held: no room
  person.move_to(next, dt_ns);
}

void SimWorld::move_robot(TimeNs dt_ns) {
  const RobotPose next = robot_.predict(dt_ns);
  const double radius = settings_.robot.radius_m;
  if (map_.disc_collides(next.x_m, next.y_m, radius)) {
    robot_.halt();  // the bumper stops the base; it does not pass through walls
    ++stats_.wall_contacts;
  } else {
    const RobotPose from = robot_.pose();
    robot_.accept(next);
    base_.roll(from, next);
  }
  const RobotPose& pose = robot_.pose();
  std::uint32_t touching = 0;
  for (std::size_t k = 0; k < people_.size(); ++k) {
    const Point2 p = people_[k].position();
    const double d = std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m);
    stats_.min_person_distance_m = std::min(stats_.min_person_distance_m, d);
    if (d >= radius + SimPerson::kBodyRadiusM) continue;
    touching |= 1u << k;
    // A collision is the start of a contact, not every step of it.
    if ((touching_mask_ & (1u << k)) != 0) continue;
    ++stats_.person_collisions;
    const double towards =
        robot_.world_vx_mps() * (p.x_m - pose.x_m) + robot_.world_vy_mps() * (p.y_m - pose.y_m);
    if (towards > kDrivenSpeedMps * d) ++stats_.person_collisions_driven;
  }
  if (touching != 0) robot_.halt();
  touching_mask_ = touching;
}

void SimWorld::render_due_sensors(TimeNs from_ns, TimeNs to_ns) {
  // Only the newest scan and frame of the interval can be read before the next step, so only
  // they are rendered (with the world as it is at the end of the step).
  const TimeNs lidar_tick = last_tick_in(from_ns, to_ns, settings_.lidar.period_ns);
  if (lidar_tick >= 0) lidar_.render(map_, people_.span(), robot_.pose(), lidar_tick);
  const TimeNs camera_tick = last_tick_in(from_ns, to_ns, settings_.camera.period_ns);
  if (camera_tick >= 0) {
    camera_.render(map_, people_.span(), robot_.pose(), camera_tick,
                   settings_.render_camera_images);
  }
}

}  // namespace socnav::hal::sim
