#include "socnav/firmware/firmware.hpp"

#include <algorithm>

#include "socnav/firmware/config_schema.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {
namespace {

constexpr std::uint16_t kEventLocaliserMap = 400;

}  // namespace

planner::NavigationOptions navigation_options(const Config& config) {
  planner::NavigationOptions o;
  o.person_radius_m = config.planner.person_radius_m;
  o.replan_window_cells = static_cast<std::int32_t>(config.planner.replan_window_cells);
  o.social_cell_m = config.planner.resolution_m;
  o.map.planning_resolution_m = config.planner.global_resolution_m;
  o.map.robot_radius_m = config.robot.radius_m;
  o.map.speck_max_pixels = config.map.speck_max_pixels;
  o.mdp.slip_probability = config.planner.slip_probability;
  o.smoothing.step_m = config.planner.path_step_m;
  o.follower.lookahead_m = config.controller.lookahead_m;
  o.follower.goal_tolerance_m = config.controller.goal_tolerance_m;
  o.follower.max_speed_mps = config.robot.max_speed_mps;
  o.follower.max_yaw_rate_radps = config.robot.max_yaw_rate_radps;
  o.follower.offset_clearance_m = config.robot.radius_m + 0.05;
  return o;
}

perception::TrackerConfig tracker_config(const Config& config) {
  perception::TrackerConfig t;
  t.birth_min_free_beams = config.perception.birth_free_beams;
  return t;
}

Firmware::Firmware(const RobotIo& io)
    : inner_io_(io),
      taps_(io, recorder_),
      io_(taps_.io()),
      supervisor_(*io_.base, events_),
      executive_(*io_.timing_clock),
      sense_(io_, snapshot_, frame_, channel_, operator_),
      legs_(snapshot_, people_),
      persons_(snapshot_, people_),
      gaze_(snapshot_, persons_),
      track_(snapshot_, frame_, people_),
      awareness_(snapshot_, frame_, people_, track_),
      localise_(snapshot_, frame_, navigation_, people_),
      belief_(snapshot_, navigation_, people_, awareness_, social_),
      plan_(snapshot_, control_status_, navigation_, motion_target_, events_, social_, people_,
            awareness_),
      control_(io_, snapshot_, motion_target_, navigation_, supervisor_, control_status_),
      report_(snapshot_, control_status_, telemetry_, channel_, operator_),
      operator_(navigation_, supervisor_, frame_,
                OperatorView{&snapshot_, &plan_, &control_status_, &people_, &awareness_,
                             &executive_, &channel_, false, &localise_}) {
  operator_.set_localise_stage(&localise_);
}

// The stage table's slots (stage_table.hpp: order, rates, budgets) and what runs in each: the
// whole schedule, read together. A slot without a handler is reported as not wired.
std::array<StageBinding, kStageCount> Firmware::stage_bindings() {
  const bool social = config_.planner.social;
  const bool vision = config_.perception.camera_people == CameraPeopleSource::kVision;
  const std::array<StageBinding, kStageCount> bindings = {{
      {StageId::kSense, &sense_},  // sensors, camera people, odometry, commands
      {StageId::kLegs, &legs_},    // leg candidates of a new scan
      {StageId::kPersons, vision ? &persons_ : nullptr},  // leg candidates confirmed in depth
      {StageId::kGaze, vision ? &gaze_ : nullptr},        // eye centres and p_gaze per head
      {StageId::kTrack, &track_},          // fusion with the camera's people, Kalman tracks
      {StageId::kAwareness, &awareness_},  // G(t) of each track
      {StageId::kLocalise, config_.localisation.enabled ? &localise_ : nullptr},  // map pose
      {StageId::kBelief, social ? &belief_ : nullptr},  // the social planner's particles
      {StageId::kPlan, &plan_},                         // global path; Go / Wait / Avoid
      {StageId::kControl, &control_},  // supervisor, follower, protective field, base command
      {StageId::kReport, &report_},    // telemetry history and the channel's telemetry
  }};
  static_assert(kStageCount == 11, "a new stage needs its row here");
  return bindings;
}

hal::Status Firmware::init(const Config& config) {
  if (!inner_io_.complete()) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "firmware: lidar, base and both clocks are required");
  }
  taps_.refresh();
  const hal::FixedString<256> problem = cross_check(config);
  if (!problem.empty()) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "%s", problem.c_str());
  }
  config_ = config;
  if (auto s = recorder_.init(static_cast<std::size_t>(recorder_ring_bytes(config))); !s) return s;

  supervisor_.configure(config.supervisor);

  control_.set_limits({static_cast<float>(config.robot.max_speed_mps),
                       static_cast<float>(config.robot.max_yaw_rate_radps)});
  navigation_.configure(navigation_options(config));

  executive_.configure(config.stage_table(), config.loop.period_us);
  const perception::Pose2 lidar_mount{config.robot.lidar_x_m, config.robot.lidar_y_m,
                                      config.robot.lidar_yaw_rad};
  SenseConfig sense;
  sense.camera_mount = {config.robot.camera_x_m, config.robot.camera_y_m,
                        config.robot.camera_yaw_rad};
  sense.lidar_mount = lidar_mount;
  sense.camera_timeout_ms = config.supervisor.camera_timeout_ms;
  sense_.configure(sense);
  channel_.configure(io_.command, config.command);
  operator_.set_social(config.planner.social);
  people_.configure(tracker_config(config));
  track_.set_lidar_mount(lidar_mount);
  if (auto s = localise_.configure(config.localisation, lidar_mount); !s) return s;
  VisionConfig vision;
  vision.camera_mount = sense.camera_mount;
  vision.lidar_mount = lidar_mount;
  vision.camera_height_m = static_cast<float>(config.robot.camera_height_m);
  vision.centre = {static_cast<float>(config.perception.gaze_centre_width),
                   static_cast<float>(config.perception.gaze_centre_height)};
  vision.camera_timeout_ms = config.supervisor.camera_timeout_ms;
  persons_.configure(vision);
  perception::CameraWorkerSetup worker;
  worker.face_finder = io_.face_finder;
  worker.people = io_.image_people;
  worker.search.slices = config.perception.people_search_slices;
  const bool learned = io_.face_finder != nullptr || io_.image_people != nullptr;
  worker.mode = learned && io_.camera_work_on_thread ? perception::CameraWorkerMode::kThread
                                                     : perception::CameraWorkerMode::kInline;
  gaze_.configure(vision, worker);
  const CameraPeople& camera_people = config.perception.camera_people == CameraPeopleSource::kVision
                                          ? gaze_.people()
                                          : snapshot_.camera_people;
  track_.set_camera_people(camera_people);
  perception::FusionConfig fusion;
  if (config.perception.camera_people == CameraPeopleSource::kVision) {
    fusion.camera_min_range_m = 0.75f;  // the depth camera's blind zone (FusionConfig)
  }
  track_.set_fusion(fusion);
  awareness_.set_camera_people(camera_people);
  track_.set_static_map(&navigation_.map(), config.perception.static_map_tolerance_m);
  ProtectiveFieldConfig field;
  field.enabled = config.controller.protective_field;
  field.robot_radius_m = config.robot.radius_m;
  field.front_margin_m = config.controller.protective_margin_m;
  control_.set_protective_field(field, lidar_mount);
  perception::AwarenessConfig awareness;
  awareness.epsilon_s = config.perception.awareness_epsilon_s;
  awareness.mode = config.perception.awareness_mode;
  awareness.decay_per_s = config.perception.awareness_decay_per_s;
  awareness.identity_doubt_m = config.perception.awareness_identity_doubt_m;
  awareness_.configure(awareness, hal::ns_to_s(hal::us_to_ns(config.loop.period_us)));
  awareness_.set_planned(config.planner.awareness);
  if (config.planner.social) {
    planner::SocialPlannerConfig sp;
    sp.model.cell_m = config.planner.resolution_m;
    sp.model.goal_reward = config.planner.goal_reward;
    sp.model.step_reward = config.planner.step_reward;
    sp.model.wait_reward = config.planner.wait_reward;
    sp.model.collision_reward = config.planner.collision_reward;
    sp.model.aware_radius_m = config.planner.aware_radius_m;
    sp.model.non_aware_radius_m = config.planner.non_aware_radius_m;
    sp.model.walker_radius_m = config.planner.walker_radius_m;
    sp.scenarios = config.planner.social_scenarios;
    sp.belief.particles = config.planner.belief_particles;
    sp.continuous = config.planner.social_model == SocialModelKind::kContinuous;
    sp.belief.awareness_error = sp.model.awareness_error;
    // G is evidence once per planning step: one cell at the robot's speed.
    sp.belief.evidence_time_s =
        config.planner.resolution_m / std::max(0.05, config.robot.max_speed_mps);
    sp.max_trials = config.planner.social_max_trials;
    sp.split_rollouts = config.planner.social_split_rollouts;
    sp.robot_speed_mps = config.robot.max_speed_mps;
    sp.robot_radius_m = config.robot.radius_m;
    sp.block_time_s = config.planner.block_time_s;
    sp.walker_guard.enabled = config.planner.walker_guard;
    sp.walker_guard.horizon_s = config.planner.walker_guard_horizon_s;
    sp.walker_guard.clearance_m = config.planner.walker_guard_clearance_m;
    // The give-way step judges walkers by the walker guard's settings, and moves at the base's.
    sp.give_way.enabled = config.planner.give_way;
    sp.give_way.speed_mps = config.robot.max_speed_mps;
    sp.give_way.max_step_m = config.planner.give_way_step_m;
    sp.passage_width_m = config.planner.passage_width_m;
    sp.passage_reach_m = config.planner.passage_reach_m;
    sp.give_way.wall_clearance_m = config.robot.radius_m + 0.05;
    const hal::alloc::Scope social_heap;
    if (auto s = social_.init(sp); !s) return s;
    init_heap_.social_planner_bytes = social_heap.bytes();
  }
  plan_.set_search_clock(inner_io_.timing_clock);
  plan_.configure(config.planner.social, hal::us_to_ns(config.loop.plan_margin_us),
                  hal::us_to_ns(config.stages[static_cast<std::size_t>(StageId::kPlan)].budget_us));
  for (const StageBinding& binding : stage_bindings()) {
    if (binding.handler != nullptr) executive_.attach(binding.id, *binding.handler);
  }
  executive_.set_deadline_handler(supervisor_);
  begin_run();
  return hal::Status::success();
}

void Firmware::begin_run() {
  begin_run({config_.map.initial_x_m, config_.map.initial_y_m, config_.map.initial_yaw_rad});
}

hal::Status Firmware::map_changed() {
  return localise_.prepare_map();
}

void Firmware::begin_run(const MapPose& initial_pose) {
  recorder_.begin_run(initial_pose);
  supervisor_.reset(io_.world_clock->now_ns());
  frame_.reset();
  sense_.set_initial_pose(initial_pose);
  channel_.reset();
  operator_.reset();
  snapshot_.status = SensorStatus{};
  snapshot_.camera_people = CameraPeople{};
  snapshot_.detected = hal::DetectedPeople{};
  snapshot_.scans_received = snapshot_.frames_received = 0;
  motion_target_ = MotionTarget{};
  control_status_ = ControlStatus{};
  people_.reset();
  persons_.reset();
  gaze_.reset();
  track_.reset();
  awareness_.reset();
  localise_.reset();
  social_.reset();
  plan_.reset();
  control_.reset();
  telemetry_.clear();
  events_.clear();
  if (hal::Status prepared = map_changed(); !prepared) {
    events_.record(io_.world_clock->now_ns(), hal::Severity::kError, kEventLocaliserMap,
                   "localisation off for this map: %s", prepared.error().message.c_str());
  }
}

void Firmware::replay_search(const planner::despot::SearchCut& cut) {
  plan_.replay_search(cut);
}

bool Firmware::run_cycle(hal::TimeNs scheduled_start_ns) {
  recorder_.begin_cycle(executive_.loop_stats().cycles, scheduled_start_ns);
  const bool met = executive_.run_cycle(io_.world_clock->now_ns(), scheduled_start_ns);
  if (recorder_.enabled()) recorder_.end_cycle(decision());
  return met;
}

CycleDecision Firmware::decision() const {
  CycleDecision d;
  d.navigation_state = static_cast<std::uint8_t>(navigation_.state());
  if (config_.planner.social) {
    const planner::SocialDecision& s = plan_.last_decision();
    d.action = static_cast<std::uint8_t>(s.action);
    d.trials = s.trials;
    d.deadline_reached = s.deadline_reached;
    d.cut = s.cut;
    const auto words = social_.random().words();
    d.planner_random = fnv1a(words.data(), sizeof words);
  }
  d.motion_mode = static_cast<std::uint8_t>(motion_target_.mode);
  d.motion_allowed = supervisor_.motion_allowed();
  d.active_stops = supervisor_.active_mask();
  std::uint64_t tracks = kFnvOffset;
  for (const perception::Track& t : people_.tracker().tracks()) {
    if (!t.confirmed) continue;
    const std::uint32_t id = t.id;
    const double x = t.state(0), y = t.state(1);
    const int g = awareness_.integrator().awareness(t.id);
    tracks = fnv1a(&id, sizeof id, tracks);
    tracks = fnv1a(&x, sizeof x, tracks);
    tracks = fnv1a(&y, sizeof y, tracks);
    tracks = fnv1a(&g, sizeof g, tracks);
  }
  d.tracks = tracks;
  return d;
}

GazeReport Firmware::gaze_report() const {
  return config_.perception.camera_people == CameraPeopleSource::kVision ? gaze_.report()
                                                                         : GazeReport{};
}

PlannerReport Firmware::planner_report() const {
  PlannerReport r;
  r.wired = config_.planner.social;
  r.go = plan_.decisions(planner::SocialAction::kGo);
  r.wait = plan_.decisions(planner::SocialAction::kWait);
  r.avoid = plan_.decisions(planner::SocialAction::kAvoid);
  r.slow = plan_.decisions(planner::SocialAction::kSlow);
  r.side_step = plan_.decisions(planner::SocialAction::kSideLeft) +
                plan_.decisions(planner::SocialAction::kSideRight);
  r.give_way = plan_.decisions(planner::SocialAction::kGiveWay);
  r.trials_total = plan_.trials_total();
  r.trials_min = r.decisions() > 0 ? plan_.trials_min() : 0;
  r.trials_max = plan_.trials_max();
  r.deadline_cut = plan_.deadline_cuts();
  r.belief_particles = config_.planner.belief_particles;
  r.belief_redraws = social_.belief_redraws();
  r.walker_guard_holds = plan_.walker_guard_holds();
  r.passage_goes = plan_.passage_goes();
  r.protective_stops = control_.protective_stops();
  return r;
}

}  // namespace socnav::firmware
