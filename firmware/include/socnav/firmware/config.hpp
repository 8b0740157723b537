#pragma once
// The firmware's configuration: one YAML file, read once at init. Every field has a default
// (the values below) and a range; config_schema.hpp lists them with their documentation, and
// `socnav_fw --print-config` prints them as a commented YAML file.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/firmware/config_choices.hpp"
#include "socnav/firmware/stage_table.hpp"
#include "socnav/firmware/supervisor_config.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/hsr.hpp"
#include "socnav/perception/awareness.hpp"
#include "socnav/perception/person_tracker.hpp"

namespace socnav::firmware {

// A text value of the configuration: an address, a device name, a file path.
using ConfigText = hal::FixedString<256>;

struct LoopConfig {
  std::uint32_t period_us = 100'000;     // 10 Hz, the paper's planning rate
  std::uint32_t plan_margin_us = 5'000;  // kept free after the planner for control and report
  std::uint32_t realtime_priority = 0;   // SCHED_FIFO priority of the loop (memory locked); 0: off
};

struct StageConfig {
  std::uint32_t budget_us = 0;
  std::uint32_t rate_divisor = 1;
};

struct RobotConfig {
  double max_speed_mps = hal::hsr::kMaxSpeedMps;
  double max_yaw_rate_radps = hal::hsr::kMaxYawRateRadps;
  double radius_m = hal::hsr::kBaseRadiusM;
  // Where the lidar sits on the base (HSR: base_range_sensor_link, 0.1675 m forward).
  double lidar_x_m = hal::hsr::kLidarForwardM;
  double lidar_y_m = 0.0;
  double lidar_yaw_rad = 0.0;
  // Where the camera's optical centre sits on the base: the simulated Xtion looks from the
  // base's centre, and the HSR's head camera sits above it.
  double camera_x_m = 0.0;
  double camera_y_m = 0.0;
  double camera_yaw_rad = 0.0;
  double camera_height_m = 1.0;  // the optical centre above the floor
};

struct PlannerConfig {
  double resolution_m = 0.75;  // the social model's cell, the paper's: the robot fits in one
  // The global MDP grid's cell. On real maps the paper's 0.75 m cells close doorways the robot
  // passes: on the Willow Garage map 2 of 20 random routes were not reached at 0.75 m, none at
  // 0.5 m (map_routes). A grid given cell by cell (a scenario's rows) is planned on its own cells.
  double global_resolution_m = 0.5;
  double slip_probability = 0.0;  // 0: deterministic moves (the MDP is then a shortest path)
  double path_step_m = 0.05;      // spacing of the smoothed path's samples
  double person_radius_m = 0.5;   // cells within this of a tracked person are marked 2
  std::uint32_t replan_window_cells = 10;  // the paper's local window
  // The social local planner (DESPOT on the paper's POMDP): Go, Wait, Avoid among people.
  bool social = true;
  std::uint32_t social_scenarios = 100;   // K, the authors' prototype
  std::uint32_t belief_particles = 5000;  // K_b, the authors' prototype
  // grid: the paper's model on 0.75 m cells (Go, Wait); continuous: people and robot in metres,
  // with Slow and side-steps as well (beyond the paper).
  SocialModelKind social_model = SocialModelKind::kGrid;
  std::uint32_t social_max_trials = 0;  // 0: as many as the cycle's time allows; N: exactly N
  // Rollouts split by observation (DESPOT's history-based default policy) or one action for all
  // of a node's scenarios. Off: on the paper scenario the two give the same figures (25 runs,
  // seed 1: no contact, 20.1 / 20.0 steps), and the blind rollout costs less per trial.
  bool social_split_rollouts = false;
  double block_time_s = 5.0;  // waiting this long leads to Avoid
  // The awareness the social planner, the walker guard and Avoid act on (baselines: ignored,
  // all_aware).
  PlannedAwareness awareness = PlannedAwareness::kObserved;
  double aware_radius_m = 0.75;     // R_aware: an aware person lets the robot pass a cell away
  double non_aware_radius_m = 1.5;  // R_non_aware: two cells from someone who has not seen it
  // R_walker: from an unaware walker, whose course the model follows (social_model.hpp). On the
  // social-force walkers' scenario, 100 runs: 29 contacts against 44 with R_non_aware.
  double walker_radius_m = 1.1;
  double goal_reward = 2000.0;  // the authors' prototype's weights
  double step_reward = -2.0;
  double wait_reward = -100.0;
  double collision_reward = -4000.0;
  // Under both models: a walker not known to be aware, followed at their tracked velocity for
  // the horizon, who would come within the clearance of the base going on (and nearer than of
  // the base standing) makes the chosen Go a Wait. The grid sees a slanting walker a cell aside.
  bool walker_guard = true;
  double walker_guard_horizon_s = 3.0;
  double walker_guard_clearance_m = 0.65;
  // Under both models: a base that is to stand (or go on) where such a walker would still come
  // within that clearance steps off their way instead, up to give_way_step_m through free map.
  bool give_way = true;
  double give_way_step_m = 0.6;
  double passage_width_m = 1.8;
  double passage_reach_m = 0.5;
};

struct ControllerConfig {
  double lookahead_m = 0.6;
  double goal_tolerance_m = 0.10;
  // A lidar return this far ahead of the base (beyond its stopping distance) that the map does
  // not explain stops forward motion, whatever the planner chose: the last guard against
  // driving into a leg the 0.75 m cells or a lagging track let through.
  bool protective_field = true;
  double protective_margin_m = 0.25;
};

struct PerceptionConfig {
  // Leg candidates this near an obstacle of the static map are the map's (a post, a table leg),
  // not a person's: 0.15 m is a leg's radius and the map's usual misalignment; 0 keeps them all.
  double static_map_tolerance_m = 0.15;
  // A track the laser alone starts only where this many beams saw through before (Leigh et al.'s
  // free-space test: 7); a person the camera saw starts one anywhere; 0: anywhere. On
  // general_tracking_moving_1 the test lifts MOTA from -9.8 % to 14.3 % (58 false positives to
  // 1). In the paper's simulation 100 runs end with more contacts (6 against 3 with the detector,
  // 8 against 3 with vision), each one looked at a walker tracked to within 0.25 m passing a
  // robot that stood beside its line: not a lost track (README).
  std::uint32_t birth_free_beams = 7;
  // G(t) turns +1 once the integral of p_gaze exceeds this (the paper's epsilon).
  double awareness_epsilon_s = 5.0;
  // latched: aware for the rest of the track once reached (the paper's experiment); decaying:
  // the integral falls back while the person looks away.
  perception::AwarenessMode awareness_mode = perception::AwarenessMode::kLatched;
  double awareness_decay_per_s = 1.0;
  // Two confirmed tracks this near may swap their people: each keeps only the awareness both had
  // (perception::AwarenessConfig::identity_doubt_m; 0: never).
  double awareness_identity_doubt_m = 0.6;
  // detector: the people a detector behind the HAL delivers (in simulation, the camera model's
  // list with the truth of each one's eye contact); vision: the persons and gaze stages on the
  // camera's own frames.
  CameraPeopleSource camera_people = CameraPeopleSource::kDetector;
  // C(R), the centre rectangle of each eye's opening, as shares of its width and height.
  double gaze_centre_width = 0.3;
  double gaze_centre_height = 0.6;
  // The face in each head's box. head_box needs no model and runs in the stage; blazeface and
  // haar run on the camera worker's thread on the robot (inline in simulation).
  FaceFinderKind face_finder = FaceFinderKind::kHeadBox;
  // The finder's model: BlazeFace's ONNX file or the cascade's XML; empty: the installed one.
  ConfigText face_model{""};
  // The camera's own search for people the laser does not see: one vertical slice of each frame,
  // the whole view every people_search_slices frames (on the camera worker's thread on the
  // robot). A person it finds and depth confirms starts a track anywhere.
  PeopleFinderKind people_finder = PeopleFinderKind::kNone;
  std::uint32_t people_search_slices = 4;
  // yolo: the network (Darknet .cfg with its .weights, or .onnx with no weights).
  ConfigText yolo_model{""};
  ConfigText yolo_weights{""};
};

struct DeviceConfig {
  LidarDriver lidar_driver = LidarDriver::kHokuyoScip;
  ConfigText lidar_host{"192.168.0.10"};  // the UST-20LX's factory address
  std::uint32_t lidar_port = 10940;
  CameraDriver camera_driver = CameraDriver::kOpenNi2;
  ConfigText camera_uri{""};  // empty: the first OpenNI2 device found
  BaseDriver base_driver = BaseDriver::kCanopen;
  ConfigText base_can_interface{"can0"};
  // The three drives' CANopen node ids: this one the right wheel, the next the left wheel, the
  // next the roll (steer) joint.
  std::uint32_t base_node_id = 1;
  // The base stops when commands stop: two cycles.
  std::uint32_t base_command_timeout_ms = 200;
  std::uint32_t base_heartbeat_ms = 50;           // the drives' heartbeat period (0x1017)
  std::uint32_t base_heartbeat_timeout_ms = 150;  // three heartbeats missed
  std::uint32_t base_mode = 9;            // 0x6060: 9 cyclic synchronous, 3 profile velocity
  double base_counts_per_rad = 10'000.0;  // the drives' position unit per joint radian
  // The published HSR-B model (base_v3), and its joints' limits.
  double base_wheel_radius_m = 0.0445;
  double base_caster_offset_m = 0.110;
  double base_tread_m = 0.266;
  double base_wheel_limit_radps = 20.8;
  double base_roll_limit_radps = 2.5;
  double base_accel_mps2 = 1.0;  // the body's ramp, which the three joints follow together
  double base_yaw_accel_radps2 = 3.0;
  double base_wheel_accel_radps2 = 60.0;  // the drives' own ramp limits
  double base_roll_accel_radps2 = 30.0;
};

struct SimConfig {
  std::uint32_t physics_step_us = 5'000;
  // Off by default: only the vision stages read the images, and they turn it on.
  bool render_camera = false;
  double lidar_noise_m = 0.01;  // UST-20LX: +-40 mm accuracy, about 10 mm repeatability
  // scip: scans go through the SCIP 2.0 emulator and the Hokuyo driver; direct: in memory.
  SimLidarLinkKind lidar_link = SimLidarLinkKind::kScip;
  // canopen: commands and odometry go through the CANopen master and three simulated CiA 402
  // drives over a socketpair bus; direct: the simulated base in memory.
  SimBaseLinkKind base_link = SimBaseLinkKind::kCanopen;
  // How the base's odometry strays from the truth (hal/sim/odometry_drift.hpp): each wheel's
  // scale error, and its random slip in each physics step. None by default.
  double odometry_right_scale_error = 0.0;
  double odometry_left_scale_error = 0.0;
  double odometry_noise = 0.0;
};

// Monte Carlo localisation on the map (planner/localisation): the pose the planner and the
// follower use is the odometry carried from the localiser's last estimate.
struct LocalisationConfig {
  bool enabled = true;
  // Each run starts with global localisation (the particles over all the free space) instead of
  // round the initial pose; the base stands until the scan has found it.
  bool start_global = false;
  std::uint32_t min_particles = 500;
  std::uint32_t max_particles = 2000;
  std::uint32_t beams = 60;
  // The spread round the initial pose (configured or set_pose).
  double initial_std_m = 0.2;
  double initial_std_rad = 0.1;
  double update_distance_m = 0.1;
  double update_angle_rad = 0.1;
  double sigma_hit_m = 0.2;
  // The odometry motion model: the HSR's omnidirectional base, or a differential drive.
  planner::DriveModel drive_model = planner::DriveModel::kOmnidirectional;
  // Its noise (alpha1-alpha5, alpha5 the omnidirectional model's across the step): a calibrated
  // base's. AMCL's defaults (0.2 each) suit any base; on the simulated HSR they double the
  // estimate's largest error.
  double odometry_alpha[5] = {0.05, 0.05, 0.05, 0.05, 0.05};
  double uncertain_std_m = 0.25;
  double lost_std_m = 1.0;
  double localised_match = 0.8;
  double lost_match = 0.5;
  // Global localisation turns the base on the spot at this rate while it searches (0: it
  // stands), and gives up after search_timeout_s; a place it finds is trusted after a full turn.
  double search_turn_radps = 0.4;
  double search_timeout_s = 180.0;
  // Until a place is found, the search weighs each scan by this share of its log-likelihood, on
  // up to search_particles particles (planner::LocaliserConfig says why).
  double search_likelihood_scale = 0.1;
  std::uint32_t search_particles = 5000;
};

// The map the robot navigates on, and where it starts on it. Until a localiser runs, the pose is
// the base's odometry carried from this initial pose (or one set over the command channel).
struct MapConfig {
  ConfigText yaml{""};  // a ROS map_server map; a relative path is taken from the config's folder
  double initial_x_m = 0.0;
  double initial_y_m = 0.0;
  double initial_yaw_rad = 0.0;
  // Groups of occupied or unknown pixels this small, free all round, are map noise to the
  // planner (never to the protective field, which sees the lidar). Off by default: a speck that
  // is real (a post, a table leg) then holds the robot at the protective field for good, as the
  // simulated depot, whose world keeps the map's specks, shows.
  std::uint32_t speck_max_pixels = 0;
};

// The operator's command and telemetry channel (UDP, one JSON line a datagram).
struct CommandConfig {
  ConfigText address{"127.0.0.1"};
  std::uint32_t port = 7460;  // 0: no channel
  // Required on any address but loopback: every command must carry it.
  ConfigText secret{""};
  std::uint32_t telemetry_period_ms = 500;  // to each watcher; 0: none
};

// The flight recorder (flight_recorder.hpp): the last seconds of the loop's inputs and decisions.
struct RecorderConfig {
  std::uint32_t seconds = 20;  // the ring holds at least this long at the loop's rate; 0: off
  // Where socnav_fw writes it: on a supervisor stop, on the operator's `record`, and on exit.
  // Empty: nowhere (socnav_sim writes it with --record).
  ConfigText directory{""};
  std::uint32_t max_files = 50;  // written by stops and commands in one run of the program
};

struct Config {
  LoopConfig loop;
  std::array<StageConfig, kStageCount> stages = default_stage_configs(kTargetStageTable);
  SupervisorConfig supervisor;
  RobotConfig robot;
  PlannerConfig planner;
  ControllerConfig controller;
  PerceptionConfig perception;
  DeviceConfig devices;
  MapConfig map;
  CommandConfig command;
  RecorderConfig recorder;
  LocalisationConfig localisation;
  SimConfig sim;

  static std::array<StageConfig, kStageCount> default_stage_configs(const StageTable& table) {
    std::array<StageConfig, kStageCount> out{};
    for (std::size_t i = 0; i < kStageCount; ++i) {
      out[i] = {table[i].budget_us, table[i].rate_divisor};
    }
    return out;
  }

  // The target's stage table with this configuration's budgets and rates.
  StageTable stage_table() const {
    StageTable table = kTargetStageTable;
    for (std::size_t i = 0; i < kStageCount; ++i) {
      table[i].budget_us = stages[i].budget_us;
      table[i].rate_divisor = stages[i].rate_divisor;
    }
    return table;
  }
};

}  // namespace socnav::firmware
