#include "socnav/firmware/config_schema.hpp"

#include <algorithm>

#include "socnav/drivers/net/ipv4.hpp"
#include "socnav/firmware/flight_recorder.hpp"

namespace socnav::firmware {
namespace {

// A choice field through the visitor, by its position among the file's names.
template <typename E>
void choice(ConfigVisitor& v, std::string_view path, E& value, const char* doc) {
  std::uint32_t index = static_cast<std::uint32_t>(value);
  v.choice(path, index, choice_names<E>(), doc);
  value = static_cast<E>(index);
}

}  // namespace

void visit_config(Config& c, ConfigVisitor& v) {
  v.u32("loop.period_us", c.loop.period_us, 10'000, 1'000'000,
        "cycle period in microseconds (100000 = 10 Hz)");
  v.u32("loop.plan_margin_us", c.loop.plan_margin_us, 0, 500'000,
        "time kept free after the planner for the control and report stages");
  v.u32("loop.realtime_priority", c.loop.realtime_priority, 0, 99,
        "SCHED_FIFO priority of the loop's thread, its memory locked (socnav_fw; 0: normal "
        "scheduling). Needs CAP_SYS_NICE or RLIMIT_RTPRIO; refused, the firmware does not start");

  for (std::size_t i = 0; i < kStageCount; ++i) {
    hal::FixedString<64> path;
    const std::string_view name = kTargetStageTable[i].name;
    path.format("stages.%.*s.budget_us", static_cast<int>(name.size()), name.data());
    v.u32(path.view(), c.stages[i].budget_us, 0, 1'000'000,
          "time budget in microseconds; an overrun is counted");
    path.format("stages.%.*s.rate_divisor", static_cast<int>(name.size()), name.data());
    v.u32(path.view(), c.stages[i].rate_divisor, 1, 100, "runs every N-th cycle");
  }

  v.u32("supervisor.lidar_timeout_ms", c.supervisor.lidar_timeout_ms, 10, 5'000,
        "stop when no new scan arrived for this long");
  v.u32("supervisor.camera_timeout_ms", c.supervisor.camera_timeout_ms, 10, 5'000,
        "stop when no new frame arrived for this long (if the camera is required)");
  v.u32("supervisor.odometry_timeout_ms", c.supervisor.odometry_timeout_ms, 10, 5'000,
        "stop when the base sent no odometry for this long");
  v.boolean("supervisor.camera_required", c.supervisor.camera_required,
            "stop without camera frames (false: track people by laser alone)");
  v.u32("supervisor.recovery_cycles", c.supervisor.recovery_cycles, 1, 100,
        "good cycles before a stop reason clears");

  v.f64("robot.max_speed_mps", c.robot.max_speed_mps, 0.01, 1.0, "linear speed limit");
  v.f64("robot.max_yaw_rate_radps", c.robot.max_yaw_rate_radps, 0.1, 3.0, "turn rate limit");
  v.f64("robot.radius_m", c.robot.radius_m, 0.05, 1.0, "radius of the base's footprint");
  v.f64("robot.lidar_x_m", c.robot.lidar_x_m, -1.0, 1.0, "lidar position on the base, forward");
  v.f64("robot.lidar_y_m", c.robot.lidar_y_m, -1.0, 1.0, "lidar position on the base, left");
  v.f64("robot.lidar_yaw_rad", c.robot.lidar_yaw_rad, -3.1416, 3.1416, "lidar heading on the base");
  v.f64("robot.camera_x_m", c.robot.camera_x_m, -1.0, 1.0, "camera position on the base, forward");
  v.f64("robot.camera_y_m", c.robot.camera_y_m, -1.0, 1.0, "camera position on the base, left");
  v.f64("robot.camera_yaw_rad", c.robot.camera_yaw_rad, -3.1416, 3.1416,
        "camera heading on the base");
  v.f64("robot.camera_height_m", c.robot.camera_height_m, 0.2, 2.5,
        "camera's optical centre above the floor (level: the image's rows to heights)");

  v.f64("planner.resolution_m", c.planner.resolution_m, 0.05, 5.0,
        "the social model's cell (the paper: 0.75 m, one robot per cell)");
  v.f64("planner.global_resolution_m", c.planner.global_resolution_m, 0.05, 5.0,
        "the global planning grid's cell (the map's pixels when those are coarser)");
  v.f64("planner.slip_probability", c.planner.slip_probability, 0.0, 0.5,
        "chance that a move ends one direction to either side");
  v.f64("planner.path_step_m", c.planner.path_step_m, 0.01, 0.5,
        "spacing of the smoothed path's samples");
  v.f64("planner.person_radius_m", c.planner.person_radius_m, 0.0, 3.0,
        "cells within this distance of a tracked person count as taken");
  v.boolean(
      "planner.social.enabled", c.planner.social,
      "choose Go, Wait or Avoid among people with DESPOT (off: follow the path whoever is there)");
  v.u32("planner.social.scenarios", c.planner.social_scenarios, 10, 2'000,
        "DESPOT's K sampled scenarios");
  choice(v, "planner.social.model", c.planner.social_model,
         "grid: the paper's POMDP on 0.75 m cells; continuous: metres, with Slow and side-steps");
  v.u32("planner.social.belief_particles", c.planner.belief_particles, 100, 50'000,
        "K_b, the particles of the belief over the people, corrected from the tracks each cycle");
  v.u32("planner.social.max_trials", c.planner.social_max_trials, 0, 1'000'000,
        "0: as many trials as the cycle's remaining time allows (the robot); N: exactly N trials, "
        "whatever the time (repeatable simulation and tests)");
  v.boolean("planner.social.split_rollouts", c.planner.social_split_rollouts,
            "the default policy's rollouts follow each observation branch with its own action "
            "(DESPOT's history-based policy); off: one action for all the node's scenarios");
  v.f64("planner.social.block_time_s", c.planner.block_time_s, 0.5, 120.0,
        "waiting this long makes the robot replan round the people (Avoid)");
  choice(v, "planner.social.awareness", c.planner.awareness,
         "the awareness the planner acts on: observed (the robot's G); baselines: ignored "
         "(everyone unaware), all_aware (everyone aware)");
  v.f64("planner.social.aware_radius_m", c.planner.aware_radius_m, 0.1, 5.0,
        "R_aware: the collision penalty's reach round a person who is aware of the robot");
  v.f64("planner.social.non_aware_radius_m", c.planner.non_aware_radius_m, 0.1, 5.0,
        "R_non_aware: its reach round a person who is not (larger)");
  v.f64("planner.social.walker_radius_m", c.planner.walker_radius_m, 0.1, 5.0,
        "R_walker: its reach round a person who is not aware and walks a course the model "
        "follows (between R_aware and R_non_aware)");
  v.f64("planner.social.goal_reward", c.planner.goal_reward, 0.0, 1e6,
        "reward for reaching the goal");
  v.f64("planner.social.step_reward", c.planner.step_reward, -1e4, 0.0,
        "reward of each step (time)");
  v.f64("planner.social.wait_reward", c.planner.wait_reward, -1e5, 0.0,
        "reward of each wait, on top");
  v.f64("planner.social.collision_reward", c.planner.collision_reward, -1e6, 0.0,
        "reward of a step that ends within R of a person");
  v.boolean("planner.social.walker_guard", c.planner.walker_guard,
            "a Go that would bring the base near a walker not known to be aware (on their tracked "
            "course) becomes Wait");
  v.f64("planner.social.walker_guard_horizon_s", c.planner.walker_guard_horizon_s, 0.5, 10.0,
        "how far ahead the walker guard follows each walker and the base");
  v.f64("planner.social.walker_guard_clearance_m", c.planner.walker_guard_clearance_m, 0.3, 3.0,
        "the least distance between the base's centre and a walker's that the guard lets the base "
        "close to");
  v.boolean("planner.social.give_way", c.planner.give_way,
            "a base that is to wait (or go on) where a walker not known to be aware would still "
            "come within the walker guard's clearance steps off their way");
  v.f64("planner.social.give_way_step_m", c.planner.give_way_step_m, 0.1, 2.0,
        "the longest give-way step, in metres, through space the map leaves free");
  v.f64("planner.social.passage_width_m", c.planner.passage_width_m, 0.0, 5.0,
        "a base the model would have wait within passage_reach_m of a passage (door, gap) "
        "narrower than this goes on through instead (0: it waits there)");
  v.f64("planner.social.passage_reach_m", c.planner.passage_reach_m, 0.0, 3.0,
        "how far before or after a passage the base counts as in it");
  v.u32("planner.replan_window_cells", c.planner.replan_window_cells, 3, 32,
        "side of the local window the Avoid replan searches");
  v.f64("controller.lookahead_m", c.controller.lookahead_m, 0.1, 3.0,
        "pure-pursuit look-ahead distance");
  v.f64("controller.goal_tolerance_m", c.controller.goal_tolerance_m, 0.01, 1.0,
        "distance from the path's end at which the robot has arrived");
  v.boolean("controller.protective_field", c.controller.protective_field,
            "stop forward motion when the lidar sees something the map does not know just ahead");
  v.f64("controller.protective_margin_m", c.controller.protective_margin_m, 0.0, 2.0,
        "free space the protective field keeps ahead of the base, beyond its stopping distance");

  choice(v, "devices.lidar.driver", c.devices.lidar_driver,
         "lidar driver: Hokuyo SCIP 2.0 over TCP, or the simulated world");
  v.text("devices.lidar.host", c.devices.lidar_host, "lidar address");
  v.u32("devices.lidar.port", c.devices.lidar_port, 1, 65'535, "lidar TCP port");
  choice(v, "devices.camera.driver", c.devices.camera_driver, "RGB-D camera driver");
  v.text("devices.camera.uri", c.devices.camera_uri,
         "OpenNI2 device URI; empty for the first device found");
  choice(v, "devices.base.driver", c.devices.base_driver,
         "base driver: CANopen (CiA 402) over SocketCAN; none, a dry run (commands are logged, "
         "nothing moves); or the simulated world");
  v.text("devices.base.can_interface", c.devices.base_can_interface, "SocketCAN interface");
  v.u32("devices.base.node_id", c.devices.base_node_id, 1, 125,
        "CANopen node id of the right wheel's drive; the left wheel's is the next, the roll "
        "joint's the one after");
  v.u32("devices.base.command_timeout_ms", c.devices.base_command_timeout_ms, 20, 2'000,
        "the base quick-stops when no command arrived for this long");
  v.u32("devices.base.heartbeat_ms", c.devices.base_heartbeat_ms, 10, 1'000,
        "the drives' heartbeat period, set at bring-up (0x1017)");
  v.u32("devices.base.heartbeat_timeout_ms", c.devices.base_heartbeat_timeout_ms, 20, 5'000,
        "the base stops when a drive's heartbeat is this late");
  v.u32("devices.base.mode", c.devices.base_mode, 3, 9,
        "CiA 402 mode of operation (0x6060): 9 cyclic synchronous velocity, 3 profile velocity");
  v.f64("devices.base.counts_per_rad", c.devices.base_counts_per_rad, 1.0, 1e7,
        "the drives' position unit per radian of the joint (velocities are counts per second)");
  v.f64("devices.base.wheel_radius_m", c.devices.base_wheel_radius_m, 0.01, 0.5,
        "radius of the twin-caster base's wheels");
  v.f64("devices.base.caster_offset_m", c.devices.base_caster_offset_m, 0.01, 0.5,
        "how far the wheels' axle trails the roll axis (zero would lose the sideways motion)");
  v.f64("devices.base.tread_m", c.devices.base_tread_m, 0.05, 1.0, "distance between the wheels");
  v.f64("devices.base.wheel_limit_radps", c.devices.base_wheel_limit_radps, 0.1, 200.0,
        "wheel speed limit; a twist beyond any joint's limit is scaled down whole");
  v.f64("devices.base.roll_limit_radps", c.devices.base_roll_limit_radps, 0.1, 50.0,
        "roll (steer) joint speed limit");
  v.f64("devices.base.accel_mps2", c.devices.base_accel_mps2, 0.05, 10.0,
        "the body's acceleration: each cycle's twist differs from the last by at most this");
  v.f64("devices.base.yaw_accel_radps2", c.devices.base_yaw_accel_radps2, 0.05, 50.0,
        "the body's turning acceleration");
  v.f64("devices.base.wheel_accel_radps2", c.devices.base_wheel_accel_radps2, 0.1, 1'000.0,
        "the wheel drives' ramp limit (0x6083, 0x6084); their quick stop is three times it");
  v.f64("devices.base.roll_accel_radps2", c.devices.base_roll_accel_radps2, 0.1, 1'000.0,
        "the roll drive's ramp limit");

  v.text("map.yaml", c.map.yaml,
         "ROS map_server map (YAML) to navigate on; a relative path is taken from the "
         "configuration's folder (socnav_fw needs one)");
  v.f64("map.initial_pose.x_m", c.map.initial_x_m, -1e5, 1e5, "where the robot starts, in the map");
  v.f64("map.initial_pose.y_m", c.map.initial_y_m, -1e5, 1e5, "where the robot starts, in the map");
  v.f64("map.initial_pose.yaw_rad", c.map.initial_yaw_rad, -3.1416, 3.1416,
        "the robot's heading at the start, in the map");
  v.u32("map.speck_max_pixels", c.map.speck_max_pixels, 0, 10'000,
        "occupied or unknown specks of at most this many pixels, free all round, are not "
        "planned round (the lidar's protective field still stops for them); 0: none");

  v.text("command.address", c.command.address,
         "IPv4 address the command channel (UDP) binds to; other than loopback it needs a secret");
  v.u32("command.port", c.command.port, 0, 65'535, "UDP port of the command channel (0: none)");
  v.text("command.secret", c.command.secret,
         "shared secret every command must carry (\"secret\"); required off loopback");
  v.u32("command.telemetry_period_ms", c.command.telemetry_period_ms, 0, 60'000,
        "telemetry to each watcher every this many milliseconds (0: none)");

  v.u32("recorder.seconds", c.recorder.seconds, 0, 600,
        "the flight recorder keeps at least the last this many seconds of the loop's inputs and "
        "decisions, 32 kB a cycle (0: off)");
  v.text("recorder.directory", c.recorder.directory,
         "socnav_fw writes the flight recording here on a supervisor stop (at most one a "
         "recorder.seconds), on the command `record` and on exit (empty: nowhere)");
  v.u32("recorder.max_files", c.recorder.max_files, 0, 10'000,
        "the most recordings socnav_fw writes for stops and commands in one run (the one on exit "
        "comes besides)");

  v.f64("perception.static_map_tolerance_m", c.perception.static_map_tolerance_m, 0.0, 1.0,
        "leg candidates this near an obstacle of the static map are taken for it, not tracked "
        "(0: track them all)");
  v.u32("perception.birth_free_beams", c.perception.birth_free_beams, 0, 255,
        "a laser-only track starts only where this many beams saw through before (Leigh et "
        "al.'s test, the default: 7); camera-seen people start anywhere; 0: anywhere");
  v.f64("perception.awareness.epsilon_s", c.perception.awareness_epsilon_s, 0.1, 60.0,
        "eye contact (integral of p_gaze) after which a person counts as aware");
  choice(v, "perception.awareness.mode", c.perception.awareness_mode,
         "latched: aware for good once reached; decaying: forgets while the person looks away");
  v.f64("perception.awareness.decay_per_s", c.perception.awareness_decay_per_s, 0.0, 10.0,
        "decaying mode: how fast the integral falls while the person looks away");
  v.f64("perception.awareness.identity_doubt_m", c.perception.awareness_identity_doubt_m, 0.0, 5.0,
        "two tracks this near may swap their people: each keeps only the awareness both had (0: "
        "never)");
  choice(v, "perception.camera_people", c.perception.camera_people,
         "detector: people from a detector behind the HAL (in simulation, the camera model's list "
         "with each one's true eye contact); vision: the persons and gaze stages on the camera's "
         "frames");
  v.f64("perception.gaze.centre_width", c.perception.gaze_centre_width, 0.05, 1.0,
        "C(R): the centre rectangle's width, as a share of the eye opening's");
  v.f64("perception.gaze.centre_height", c.perception.gaze_centre_height, 0.05, 1.0,
        "C(R): the centre rectangle's height, as a share of the eye opening's");
  choice(v, "perception.gaze.face_finder", c.perception.face_finder,
         "head_box: the head's box from depth is the face; blazeface or haar (built with OpenCV): "
         "a face detector in the head's box, on a thread of its own on the robot");
  v.text("perception.gaze.face_model", c.perception.face_model,
         "the face finder's model file (BlazeFace ONNX or Haar XML); empty: the installed one");
  choice(v, "perception.people_search.finder", c.perception.people_finder,
         "the camera's own search for people the laser does not see: none; hog or yolo (built "
         "with OpenCV); camera_model (socnav_sim only: the camera model stands in for a detector)");
  v.u32("perception.people_search.slices", c.perception.people_search_slices, 1, 16,
        "one vertical slice of each frame is searched: the whole view every this many frames");
  v.text("perception.people_search.yolo_model", c.perception.yolo_model,
         "yolo: the network, a Darknet .cfg (with yolo_weights) or an .onnx");
  v.text("perception.people_search.yolo_weights", c.perception.yolo_weights,
         "yolo: the Darknet weights for a .cfg; empty for ONNX");

  v.boolean("localisation.enabled", c.localisation.enabled,
            "Monte Carlo localisation on the map: the scan keeps the odometry on the map (off: "
            "odometry alone, from the initial pose)");
  v.boolean("localisation.start_global", c.localisation.start_global,
            "start each run with global localisation (the particles over the map's free space) "
            "instead of round the initial pose; the base stands until the scan has found it");
  v.u32("localisation.min_particles", c.localisation.min_particles, 10, 5'000,
        "the fewest particles KLD-sampling keeps");
  v.u32("localisation.max_particles", c.localisation.max_particles, 10, 5'000,
        "the most particles (and how many a set pose or global localisation spreads)");
  v.u32("localisation.beams", c.localisation.beams, 4, 1'081, "beams weighed per update");
  v.f64("localisation.initial_std_m", c.localisation.initial_std_m, 0.0, 10.0,
        "the particles' spread round the initial or a set pose");
  v.f64("localisation.initial_std_rad", c.localisation.initial_std_rad, 0.0, 3.1416,
        "their heading's spread");
  v.f64("localisation.update_distance_m", c.localisation.update_distance_m, 0.0, 5.0,
        "the base moves this far, or turns update_angle_rad, between updates");
  v.f64("localisation.update_angle_rad", c.localisation.update_angle_rad, 0.0, 3.1416,
        "see update_distance_m");
  v.f64("localisation.sigma_hit_m", c.localisation.sigma_hit_m, 0.01, 2.0,
        "the likelihood field's spread of a beam's end round the nearest wall");
  choice(v, "localisation.drive_model", c.localisation.drive_model,
         "the odometry motion model: omni, a holonomic base that steps sideways without turning "
         "(the HSR's); differential, a base that goes only where it heads");
  v.f64("localisation.odometry_alpha1", c.localisation.odometry_alpha[0], 0.0, 10.0,
        "odometry motion model: turn noise from turning");
  v.f64("localisation.odometry_alpha2", c.localisation.odometry_alpha[1], 0.0, 10.0,
        "turn noise from driving");
  v.f64("localisation.odometry_alpha3", c.localisation.odometry_alpha[2], 0.0, 10.0,
        "distance noise from driving");
  v.f64("localisation.odometry_alpha4", c.localisation.odometry_alpha[3], 0.0, 10.0,
        "distance noise from turning");
  v.f64("localisation.odometry_alpha5", c.localisation.odometry_alpha[4], 0.0, 10.0,
        "omni: noise across the step from driving");
  v.f64("localisation.uncertain_std_m", c.localisation.uncertain_std_m, 0.01, 10.0,
        "a position standard deviation above this is uncertain");
  v.f64("localisation.lost_std_m", c.localisation.lost_std_m, 0.02, 100.0,
        "above this lost: the base stops and no goal is taken");
  v.f64("localisation.localised_match", c.localisation.localised_match, 0.0, 1.0,
        "the share of beams that must end at a wall of the map for the pose to be localised");
  v.f64("localisation.lost_match", c.localisation.lost_match, 0.0, 1.0,
        "below this share the robot is lost");
  v.f64("localisation.search_turn_radps", c.localisation.search_turn_radps, 0.0, 1.0,
        "global localisation turns the base on the spot at this rate while it searches, and "
        "trusts a place it finds after a full turn (0: it stands and trusts its first fix)");
  v.f64("localisation.search_timeout_s", c.localisation.search_timeout_s, 1.0, 3'600.0,
        "a global search that has confirmed no place by then gives up: the base stands, lost");
  v.f64("localisation.search_likelihood_scale", c.localisation.search_likelihood_scale, 0.001, 1.0,
        "until it finds a place, a search weighs each scan by this share of its log-likelihood: "
        "a flatter likelihood, so that near misses of the true pose live on");
  v.u32("localisation.search_particles", c.localisation.search_particles, 10, 5'000,
        "the most particles a search keeps until it finds a place");

  v.f64("sim.odometry_drift.right_scale_error", c.sim.odometry_right_scale_error, -0.5, 0.5,
        "the right wheel's odometry reads this share too far (0.02: 2 %)");
  v.f64("sim.odometry_drift.left_scale_error", c.sim.odometry_left_scale_error, -0.5, 0.5,
        "the left wheel's");
  v.f64("sim.odometry_drift.noise", c.sim.odometry_noise, 0.0, 1.0,
        "each wheel's random slip in a physics step, as a share of its travel (standard "
        "deviation)");
  v.u32("sim.physics_step_us", c.sim.physics_step_us, 1'000, 50'000,
        "integration step of the simulated world");
  v.boolean("sim.render_camera", c.sim.render_camera,
            "render the simulated camera's images (the people list is always made)");
  v.f64("sim.lidar_noise_m", c.sim.lidar_noise_m, 0.0, 0.5,
        "standard deviation of the simulated range noise");
  choice(
      v, "sim.lidar_link", c.sim.lidar_link,
      "socnav_sim: scip, simulated scans reach the firmware through the SCIP 2.0 emulator and the "
      "Hokuyo driver over loopback TCP; direct: in memory");
  choice(v, "sim.base_link", c.sim.base_link,
         "socnav_sim: canopen, commands and odometry go through the CANopen master and three "
         "simulated CiA 402 drives over a socketpair bus; direct: the simulated base in memory");
}

std::uint64_t recorder_ring_bytes(const Config& c) {
  const std::uint64_t cycles_per_s = std::max<std::uint64_t>(1, 1'000'000 / c.loop.period_us);
  return std::uint64_t{c.recorder.seconds} * cycles_per_s * FlightRecorder::kMaxFrameBytes;
}

hal::FixedString<256> cross_check(const Config& c) {
  hal::FixedString<256> problem;
  std::uint64_t budgets_us = 0;
  for (const StageConfig& s : c.stages) budgets_us += s.budget_us;
  const std::uint64_t recorder_mb = recorder_ring_bytes(c) >> 20;
  if (budgets_us > c.loop.period_us) {
    problem.format("stages: the budgets add up to %llu us, more than loop.period_us = %u",
                   static_cast<unsigned long long>(budgets_us), c.loop.period_us);
  } else if (recorder_mb > kMaxRecorderRingMb) {
    problem.format(
        "recorder.seconds = %u at loop.period_us = %u needs a %llu MB ring (32 kB a "
        "cycle): at most %llu MB",
        c.recorder.seconds, c.loop.period_us, static_cast<unsigned long long>(recorder_mb),
        static_cast<unsigned long long>(kMaxRecorderRingMb));
  } else if (c.planner.aware_radius_m > c.planner.non_aware_radius_m) {
    problem.format(
        "planner.social.aware_radius_m = %.2f must not exceed non_aware_radius_m = %.2f "
        "(an unaware person is the one to keep away from)",
        c.planner.aware_radius_m, c.planner.non_aware_radius_m);
  } else if (c.planner.walker_radius_m < c.planner.aware_radius_m ||
             c.planner.walker_radius_m > c.planner.non_aware_radius_m) {
    problem.format(
        "planner.social.walker_radius_m = %.2f must lie between aware_radius_m = %.2f and "
        "non_aware_radius_m = %.2f",
        c.planner.walker_radius_m, c.planner.aware_radius_m, c.planner.non_aware_radius_m);
  } else if (c.localisation.min_particles > c.localisation.max_particles ||
             c.localisation.min_particles > c.localisation.search_particles) {
    problem.format(
        "localisation.min_particles = %u must not exceed max_particles = %u or search_particles "
        "= %u",
        c.localisation.min_particles, c.localisation.max_particles,
        c.localisation.search_particles);
  } else if (c.localisation.uncertain_std_m >= c.localisation.lost_std_m ||
             c.localisation.lost_match > c.localisation.localised_match) {
    problem.format(
        "localisation: uncertain_std_m = %.2f must be below lost_std_m = %.2f, and lost_match "
        "= %.2f at most localised_match = %.2f",
        c.localisation.uncertain_std_m, c.localisation.lost_std_m, c.localisation.lost_match,
        c.localisation.localised_match);
  } else if (c.loop.plan_margin_us >= c.loop.period_us) {
    problem.format("loop.plan_margin_us = %u must be less than loop.period_us = %u",
                   c.loop.plan_margin_us, c.loop.period_us);
  } else if (std::uint32_t address = 0;
             !drivers::net::parse_ipv4(c.command.address.view(), address)) {
    problem.format("command.address = '%s' is not an IPv4 address", c.command.address.c_str());
  } else if (!drivers::net::is_loopback(address) && c.command.port != 0 &&
             c.command.secret.empty()) {
    problem.format(
        "command.address = %s is reachable from other machines: set command.secret, "
        "which every command must then carry",
        c.command.address.c_str());
  } else if (c.command.secret.size() > 64) {
    problem.format("command.secret is %zu characters long: at most 64", c.command.secret.size());
  } else if (std::uint64_t{c.devices.base_command_timeout_ms} * 1000 <= c.loop.period_us) {
    problem.format(
        "devices.base.command_timeout_ms = %u must be longer than one cycle "
        "(loop.period_us = %u), or the base stops between commands",
        c.devices.base_command_timeout_ms, c.loop.period_us);
  } else if (c.perception.camera_people == CameraPeopleSource::kVision &&
             c.devices.camera_driver == CameraDriver::kNone) {
    problem.assign(
        "perception.camera_people = vision needs a camera: devices.camera.driver is none");
  } else if (c.perception.face_finder != FaceFinderKind::kHeadBox &&
             c.perception.camera_people != CameraPeopleSource::kVision) {
    problem.format(
        "perception.gaze.face_finder = %s is the vision stages' finder: set "
        "perception.camera_people to vision, or the face finder to head_box",
        name_of(c.perception.face_finder).data());
  } else if (c.perception.people_finder != PeopleFinderKind::kNone &&
             c.perception.camera_people != CameraPeopleSource::kVision) {
    problem.format(
        "perception.people_search.finder = %s is the vision stages' search: set "
        "perception.camera_people to vision, or the finder to none",
        name_of(c.perception.people_finder).data());
  } else if (c.perception.people_finder == PeopleFinderKind::kYolo &&
             c.perception.yolo_model.empty()) {
    problem.assign(
        "perception.people_search.finder = yolo needs perception.people_search.yolo_model (no "
        "network ships with the firmware)");
  } else if (c.devices.base_mode != 3 && c.devices.base_mode != 9) {
    problem.format(
        "devices.base.mode = %u: the base drives in velocity, 9 (cyclic synchronous) or 3 "
        "(profile velocity)",
        c.devices.base_mode);
  } else if (c.devices.base_heartbeat_timeout_ms <= c.devices.base_heartbeat_ms) {
    problem.format(
        "devices.base.heartbeat_timeout_ms = %u must be longer than devices.base.heartbeat_ms = "
        "%u, or every heartbeat would be late",
        c.devices.base_heartbeat_timeout_ms, c.devices.base_heartbeat_ms);
  }
  return problem;
}

}  // namespace socnav::firmware
