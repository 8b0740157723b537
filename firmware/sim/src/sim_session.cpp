#include "socnav/sim/sim_session.hpp"

#include <cmath>
#include <cstdio>

#include "socnav/firmware/base_link_config.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {

hal::sim::WorldSettings world_settings(const Config& config) {
  hal::sim::WorldSettings s;
  s.robot.max_speed_mps = config.robot.max_speed_mps;
  s.robot.max_yaw_rate_radps = config.robot.max_yaw_rate_radps;
  s.robot.radius_m = config.robot.radius_m;
  s.lidar.range_noise_sigma_m = config.sim.lidar_noise_m;
  // The vision stages read the images; the detector's people are made without them.
  s.render_camera_images =
      config.sim.render_camera || config.perception.camera_people == CameraPeopleSource::kVision;
  s.physics_step_ns = hal::us_to_ns(config.sim.physics_step_us);
  s.base_command_timeout_ns = hal::ms_to_ns(config.devices.base_command_timeout_ms);
  // The people's truth uses the robot's epsilon, so that a robot that judges gaze right learns
  // awareness when it truly arises.
  s.aware_after_s = config.perception.awareness_epsilon_s;
  s.odometry_drift.right_scale_error = config.sim.odometry_right_scale_error;
  s.odometry_drift.left_scale_error = config.sim.odometry_left_scale_error;
  s.odometry_drift.noise = config.sim.odometry_noise;
  return s;
}

double route_time_limit_s(double straight_m, double max_speed_mps) {
  return 30.0 + 3.0 * straight_m / max_speed_mps;
}

SimSession::SimSession()
    : io_{&lidar_link_,    &world_.camera(), &world_.camera(), &base_link_,
          &world_.clock(), &timing_clock_,   &command_link_},
      firmware_(io_) {}

hal::Status SimSession::init(const Config& config, hal::CommandLink* operator_link,
                             perception::FaceFinder* face_finder,
                             perception::ImagePersonFinder* people_finder) {
  io_.command = operator_link != nullptr ? operator_link : &command_link_;
  io_.face_finder = face_finder;
  camera_model_people_.set_camera_height_m(config.robot.camera_height_m);
  io_.image_people = config.perception.people_finder == PeopleFinderKind::kCameraModel
                         ? &camera_model_people_
                         : people_finder;
  io_.camera_work_on_thread = false;
  world_.set_replay(&crowd_);
  // With the vision stages the camera model's people list (and its truth of eye contact) stays
  // out of the loop: only the frames go in.
  io_.people = config.perception.camera_people == CameraPeopleSource::kVision
                   ? nullptr
                   : static_cast<hal::PeopleDetector*>(&world_.camera());
  settings_ = world_settings(config);
  timing_clock_.steal_per_reading(0);
  world_allocations_ = 0;
  hal::Status link = lidar_link_.init(config.sim.lidar_link == SimLidarLinkKind::kScip);
  if (!link) return link;
  base_link_.init(config.sim.base_link == SimBaseLinkKind::kCanopen, canopen_base_config(config));
  return firmware_.init(config);
}

hal::Result<planner::LoadedMap> SimSession::load_map_file(const char* yaml_path) {
  auto loaded = firmware_.navigation().load_map_file(yaml_path);
  map_loaded_ = false;
  if (!loaded) return loaded;
  // The simulated world's walls: whatever the map does not know to be free.
  const planner::ObstacleMap& map = firmware_.navigation().map();
  for (std::uint32_t j = 0; j < map.height(); ++j) {
    for (std::uint32_t i = 0; i < map.width(); ++i) {
      map_cells_[std::size_t{j} * map.width() + i] =
          map.state(i, j) == planner::PixelState::kFree ? 0 : 1;
    }
  }
  map_loaded_ = true;
  return loaded;
}

hal::Result<hal::sim::Scenario> SimSession::scenario(const hal::sim::ScenarioTemplate& t,
                                                     std::uint64_t seed) {
  hal::sim::Scenario s = hal::sim::draw_scenario(t, seed);
  if (!t.map_file.empty()) {
    if (!map_loaded_) {
      return hal::Error::make(hal::ErrorCode::kUnavailable,
                              "scenario '%s': its map %s is not loaded", t.name.c_str(),
                              t.map_file.c_str());
    }
    const planner::ObstacleMap& map = firmware_.navigation().map();
    s.map_cells = {map_cells_.data(), std::size_t{map.width()} * map.height()};
    s.map_width = map.width();
    s.map_height = map.height();
    s.map_resolution_m = map.resolution_m();
    s.map_origin_x_m = map.origin_x_m();
    s.map_origin_y_m = map.origin_y_m();
  }
  if (s.time_limit_ns <= 0) {
    const double straight_m =
        std::hypot(s.goal.x_m - s.robot_start.x_m, s.goal.y_m - s.robot_start.y_m);
    const double time_s = route_time_limit_s(straight_m, settings_.robot.max_speed_mps);
    s.time_limit_ns = static_cast<hal::TimeNs>(time_s * 1e9);
  }
  crowd_left_out_ = 0;
  if (s.crowd) {
    if (crowd_.people() == 0) {
      return hal::Error::make(hal::ErrorCode::kUnavailable,
                              "scenario '%s': its crowd %s is not loaded", t.name.c_str(),
                              t.crowd.file.c_str());
    }
    const auto free_slots =
        static_cast<std::uint32_t>(hal::sim::Scenario::kMaxPeople - s.people.size());
    crowd_left_out_ = crowd_.schedule(s.crowd_start_s, hal::ns_to_s(s.time_limit_ns), free_slots);
    for (std::uint32_t slot = 0; slot < crowd_.slots_used(); ++slot) {
      hal::sim::PersonSpec replayed;
      replayed.mode = hal::sim::WalkMode::kReplay;
      replayed.replay_slot = slot;
      replayed.replay_start_ns = static_cast<hal::TimeNs>(s.crowd_start_s * 1e9);
      replayed.awareness = t.crowd.awareness;
      (void)s.people.try_push_back(replayed);  // within the free slots
    }
  }
  return s;
}

hal::Status SimSession::begin_run(const hal::sim::Scenario& scenario, std::uint64_t seed) {
  hal::Status loaded = world_.load(scenario, settings_, seed);
  if (!loaded) return loaded;
  scenario_ = scenario;
  seed_ = seed;
  hal::Status lidar = lidar_link_.begin_run();
  if (!lidar) return lidar;
  hal::Status base = base_link_.begin_run();
  if (!base) return base;
  planner::Navigation& nav = firmware_.navigation();
  if (!scenario.map_rows.empty()) {
    // A built-in map: the robot knows the world's walls (the paper maps in advance).
    const hal::sim::SimMap& m = world_.map();
    for (std::uint32_t j = 0; j < m.height(); ++j) {
      for (std::uint32_t i = 0; i < m.width(); ++i) {
        map_cells_[std::size_t{j} * m.width() + i] = m.cell_occupied(i, j) ? 1 : 0;
      }
    }
    hal::Status set =
        nav.set_map(m.width(), m.height(), m.resolution_m(), m.origin_x_m(), m.origin_y_m(),
                    {map_cells_.data(), std::size_t{m.width()} * m.height()});
    if (!set) return set;
    map_loaded_ = false;  // the cells now hold the built-in map, not a loaded one
  }
  // Said before anything moves: a start off the free map, or a goal the robot cannot reach.
  const hal::sim::RobotPose& start = scenario.robot_start;
  if (hal::Status free = nav.check_free(start.x_m, start.y_m); !free) {
    return hal::Error::make(free.error().code, "the start: %s", free.error().message.c_str());
  }
  if (io_.command == &command_link_) {
    hal::Status goal = nav.check_goal(scenario.goal.x_m, scenario.goal.y_m, start.x_m, start.y_m);
    if (!goal) return goal;
  }
  if (!scenario.faults.empty()) (void)apply_faults(0.0);
  fault_on_ = false;
  firmware_.begin_run(MapPose{start.x_m, start.y_m, start.yaw_rad});
  raw_frame_.reset();
  command_link_.clear();
  if (io_.command == &command_link_) {
    // The goal as an operator sends it; the first cycle's sense stage carries it out. %.17g: the
    // same double comes back.
    char line[160];
    std::snprintf(line, sizeof line, "{\"cmd\":\"goal\",\"x\":%.17g,\"y\":%.17g}",
                  scenario.goal.x_m, scenario.goal.y_m);
    (void)command_link_.post(line);
  }
  for (PersonTrail& t : trails_) t.points.clear();
  return hal::Status::success();
}

void SimSession::run_cycles(std::uint64_t max_cycles, SimRunResult& result, bool stop_at_goal) {
  const hal::TimeNs period_ns = hal::us_to_ns(firmware_.config().loop.period_us);
  if (max_cycles == 0) max_cycles = static_cast<std::uint64_t>(scenario_.time_limit_ns / period_ns);
  start_result(result);
  for (std::uint64_t cycle = 0; cycle < max_cycles; ++cycle) {
    run_cycle(result);
    if (stop_at_goal && world_.stats().reached_goal) break;
  }
  finish_result(result);
}

void SimSession::start_result(SimRunResult& result) {
  MetricsSettings metrics;
  metrics.step_s = firmware_.config().planner.resolution_m / firmware_.config().robot.max_speed_mps;
  meter_ = RunMeter(metrics);
  result = SimRunResult{};
  result.seed = seed_;
  for (const hal::sim::PersonSpec& p : scenario_.people) {
    ++result.people;
    if (p.looks_at_robot) ++result.people_looking;
  }
  for (std::size_t k = 0; k < kStageCount; ++k) {
    stage_totals_us_[k] = firmware_.executive().stage_stats(static_cast<StageId>(k)).total_us();
  }
}

bool SimSession::apply_faults(double t_s) {
  bool lidar = false, camera = false, any = false;
  BaseFaults base;
  double stolen_ms = 0.0;
  for (const hal::sim::ScenarioFault& f : scenario_.faults) {
    if (!f.active_at(t_s)) continue;
    any = true;
    switch (f.kind) {
      case hal::sim::FaultKind::kLidarDropout:
        lidar = true;
        break;
      case hal::sim::FaultKind::kCameraFreeze:
        camera = true;
        break;
      case hal::sim::FaultKind::kCpuHog:
        stolen_ms = std::max(stolen_ms, f.stolen_ms);
        break;
      case hal::sim::FaultKind::kBaseDriveFault:
        base.drive_fault = true;
        break;
      case hal::sim::FaultKind::kBaseHeartbeatLoss:
        base.heartbeat_loss = true;
        break;
      case hal::sim::FaultKind::kBaseBusOff:
        base.bus_off = true;
        break;
    }
  }
  base_link_.set_faults(base);
  world_.lidar().set_fault(lidar ? hal::sim::SensorFault::kStall : hal::sim::SensorFault::kNone);
  world_.camera().set_fault(camera ? hal::sim::SensorFault::kStall : hal::sim::SensorFault::kNone);
  timing_clock_.steal_per_reading(static_cast<hal::TimeNs>(stolen_ms * 1e6));
  return any;
}

void SimSession::run_cycle(SimRunResult& result, hal::TimeNs scheduled_start_ns) {
  const hal::TimeNs period_ns = hal::us_to_ns(firmware_.config().loop.period_us);
  // Only a scenario with faults drives the sensors' faults (a test may set them by hand).
  fault_on_ = !scenario_.faults.empty() && apply_faults(hal::ns_to_s(world_.now_ns()));
  firmware_.run_cycle(scheduled_start_ns);
  const TraceAction action = planned_action();
  const hal::sim::WorldStats before = world_.stats();
  const hal::sim::RobotPose cycle_truth = world_.robot().pose();
  const auto people = world_.people();
  for (std::size_t k = 0; k < people.size(); ++k)
    (void)trails_[k].points.push(people[k].position());
  const hal::alloc::Scope step_allocations;
  lidar_link_.step_world(period_ns);
  world_allocations_ += step_allocations.allocations();
  record_trace(action, before, cycle_truth);
  meter_.add(trace_);
  if (trace_sink_ != nullptr) trace_sink_->write(trace_);
  ++result.cycles;
}

void SimSession::finish_result(SimRunResult& result) const {
  result.metrics = meter_.result();
  const Supervisor& supervisor = firmware_.supervisor();
  result.stopped_cycles = supervisor.stopped_cycles();
  for (std::size_t r = 0; r < kStopReasonCount; ++r) {
    const auto reason = static_cast<StopReason>(r);
    result.stops[r] = supervisor.stop_count(reason);
    result.recoveries[r] = result.stops[r] - (supervisor.active(reason) ? 1 : 0);
  }
}

TraceAction SimSession::planned_action() const {
  if (firmware_.navigation().state() != planner::NavigationState::kFollowing) return std::nullopt;
  if (!firmware_.config().planner.social) return planner::SocialAction::kGo;
  const planner::SocialDecision& d = firmware_.plan_stage().last_decision();
  if (d.no_path) return std::nullopt;
  return d.action;
}

void SimSession::record_trace(TraceAction action, const hal::sim::WorldStats& before,
                              const hal::sim::RobotPose& cycle_truth) {
  const hal::sim::WorldStats& after = world_.stats();
  const hal::sim::SimRobot& robot = world_.robot();
  trace_.run = run_index_;
  trace_.seed = seed_;
  trace_.cycle = firmware_.executive().loop_stats().cycles;
  trace_.t_s = hal::ns_to_s(world_.now_ns());
  trace_.robot_x_m = robot.pose().x_m;
  trace_.robot_y_m = robot.pose().y_m;
  trace_.robot_yaw_rad = robot.pose().yaw_rad;
  trace_.robot_speed_mps = robot.speed_mps();
  trace_.cycle_truth_x_m = cycle_truth.x_m;
  trace_.cycle_truth_y_m = cycle_truth.y_m;
  trace_.cycle_truth_yaw_rad = cycle_truth.yaw_rad;
  const SensorSnapshot& snapshot = firmware_.snapshot();
  trace_.estimate_x_m = snapshot.odometry.x_m;
  trace_.estimate_y_m = snapshot.odometry.y_m;
  trace_.estimate_yaw_rad = snapshot.odometry.yaw_rad;
  // The raw odometry carried from where the run started, as the robot without a localiser would.
  if (!raw_frame_.anchored() && snapshot.status.last_odometry_ns >= 0) {
    const hal::sim::RobotPose& start = scenario_.robot_start;
    raw_frame_.anchor({start.x_m, start.y_m, start.yaw_rad}, snapshot.odometry_raw,
                      PoseSource::kConfiguration);
  }
  const hal::Odometry raw =
      raw_frame_.anchored() ? raw_frame_.to_map(snapshot.odometry_raw) : snapshot.odometry;
  trace_.odometry_x_m = raw.x_m;
  trace_.odometry_y_m = raw.y_m;
  trace_.odometry_yaw_rad = raw.yaw_rad;
  trace_.localisation_lost = snapshot.status.localisation_lost;
  trace_.localised =
      firmware_.localise_stage().status().health == planner::LocaliserHealth::kLocalised;
  trace_.pose_known = raw_frame_.anchored();
  trace_.action = action;
  trace_.motion_allowed = firmware_.control_status().motion_allowed;
  trace_.held_by_field = firmware_.control_status().held_by_field;
  trace_.fault_active = fault_on_;
  const std::uint32_t contacts = after.person_collisions - before.person_collisions;
  trace_.contacts_robot = after.person_collisions_driven - before.person_collisions_driven;
  trace_.contacts_walker = contacts - trace_.contacts_robot;
  trace_.wall_contacts = after.wall_contacts - before.wall_contacts;
  trace_.reached_goal = after.reached_goal;
  trace_.people.clear();
  for (const hal::sim::SimPerson& p : world_.people()) {
    if (!p.present()) continue;  // a recorded person not yet in, or gone
    const std::uint32_t id = p.mode() == hal::sim::WalkMode::kReplay
                                 ? TracePerson::kRecordedIdBase + p.recorded_person()
                                 : p.id();
    TracePerson person{id, p.position().x_m, p.position().y_m, p.aware(), false, false};
    person.tracked = nearest_track(p.position(), person.aware_est);
    (void)trace_.people.try_push_back(person);  // the same capacity as the scenario's
  }
  trace_.tracks.clear();
  for (const perception::Track& t : firmware_.people().tracker().tracks()) {
    if (!t.confirmed) continue;
    (void)trace_.tracks.try_push_back(
        {t.id, t.state(0), t.state(1), firmware_.awareness().awareness(t.id) == 1});
  }
  for (std::size_t k = 0; k < kStageCount; ++k) {
    const std::uint64_t total =
        firmware_.executive().stage_stats(static_cast<StageId>(k)).total_us();
    trace_.stage_us[k] = static_cast<std::uint32_t>(total - stage_totals_us_[k]);
    stage_totals_us_[k] = total;
  }
}

bool SimSession::nearest_track(hal::sim::Point2 person, bool& aware) const {
  // The confirmed track nearest the person, within a cell (the odometry frame is the world's).
  constexpr double kSameM = 0.75;
  double best = kSameM;
  bool found = false;
  aware = false;
  for (const perception::Track& t : firmware_.people().tracker().tracks()) {
    if (!t.confirmed) continue;
    const double d = std::hypot(t.state(0) - person.x_m, t.state(1) - person.y_m);
    if (d < best) {
      best = d;
      found = true;
      aware = firmware_.awareness().awareness(t.id) == 1;
    }
  }
  return found;
}

hal::Status SimSession::run(const hal::sim::Scenario& scenario, std::uint64_t seed,
                            std::uint64_t max_cycles, SimRunResult& result) {
  hal::Status begun = begin_run(scenario, seed);
  if (!begun) return begun;
  run_cycles(max_cycles, result);
  return hal::Status::success();
}

}  // namespace socnav::firmware
