#pragma once
// The firmware: the executive, the supervisor and the stages over one set of devices, all in
// static storage. Initialisation is the only phase that may allocate; after init() returns the
// loop touches no heap, and the executive counts it to prove so.
#include <cstdint>

#include "socnav/firmware/base_io_report.hpp"
#include "socnav/firmware/command_channel.hpp"
#include "socnav/firmware/config.hpp"
#include "socnav/firmware/cycle_decision.hpp"
#include "socnav/firmware/executive.hpp"
#include "socnav/firmware/flight_recorder.hpp"
#include "socnav/firmware/localise_stage.hpp"
#include "socnav/firmware/map_frame.hpp"
#include "socnav/firmware/motion_target.hpp"
#include "socnav/firmware/operator_commands.hpp"
#include "socnav/firmware/people_stages.hpp"
#include "socnav/firmware/planner_report.hpp"
#include "socnav/firmware/recording_taps.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stages.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/firmware/telemetry.hpp"
#include "socnav/firmware/vision_stages.hpp"
#include "socnav/hal/event_log.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/navigation.hpp"

namespace socnav::firmware {

// The planner and follower settings a configuration asks for.
planner::NavigationOptions navigation_options(const Config& config);
// The tracker's settings in the loop (laser_eval starts from them too).
perception::TrackerConfig tracker_config(const Config& config);

// The heap each module's initialisation took (the allocation counter's bytes).
struct InitHeap {
  std::uint64_t social_planner_bytes = 0;  // DESPOT's pools, the belief's particles
};

// A slot of the stage table and the stage that runs in it (nullptr: not wired).
struct StageBinding {
  StageId id;
  StageHook* handler;
};

class Firmware {
 public:
  // `io` must outlive the firmware. Its base and clocks are bound here; the other devices and
  // the command link are read when init() is called. Every device call goes through the flight
  // recorder's taps. The object is large (it holds a camera frame): give it static storage.
  explicit Firmware(const RobotIo& io);
  Firmware(const Firmware&) = delete;
  Firmware& operator=(const Firmware&) = delete;

  // Applies the configuration, resets every statistic and starts counting allocations.
  hal::Status init(const Config& config);
  // Starts a new run on the same devices (a new simulated episode): clears the supervisor, the
  // sensor snapshot, the map frame and the telemetry, keeps the timing statistics. The robot
  // stands at `initial_pose` (map frame) when the base's first odometry arrives; without it, at
  // the configured map.initial_pose.
  void begin_run();
  void begin_run(const MapPose& initial_pose);
  // After a map is loaded or set on navigation() outside begin_run (socnav_fw loads its map
  // after init): builds what is derived from it, the localiser's likelihood field. begin_run
  // does it too. Initialisation only.
  hal::Status map_changed();
  // One cycle of the loop. `scheduled_start_ns` as for Executive::run_cycle.
  bool run_cycle(hal::TimeNs scheduled_start_ns = -1);
  // A replay (replayer.hpp): the next cycle's search stops where the recorded one did.
  void replay_search(const planner::despot::SearchCut& cut);

  const Executive& executive() const { return executive_; }
  const Supervisor& supervisor() const { return supervisor_; }
  const SensorSnapshot& snapshot() const { return snapshot_; }
  const TelemetryHistory& telemetry() const { return telemetry_; }
  const hal::EventLog& events() const { return events_; }
  const perception::LaserPeople& people() const { return people_; }
  const TrackStage& track_stage() const { return track_; }
  const PersonsStage& persons_stage() const { return persons_; }
  const GazeStage& gaze_stage() const { return gaze_; }
  const perception::AwarenessIntegrator& awareness() const { return awareness_.integrator(); }
  const PlanStage& plan_stage() const { return plan_; }
  const LocaliseStage& localise_stage() const { return localise_; }
  const ControlStage& control_stage() const { return control_; }
  const ControlStatus& control_status() const { return control_status_; }
  const planner::SocialPlanner& social_planner() const { return social_; }
  // The social planner's figures for the timing report (not wired without the social planner).
  PlannerReport planner_report() const;
  // The gaze stage's figures (not wired unless perception.camera_people is vision).
  GazeReport gaze_report() const;
  BaseIoReport base_io_report() const { return {sense_.base_reads(), control_.base_commands()}; }
  const MapFrame& map_frame() const { return frame_; }
  const CommandChannel& command_channel() const { return channel_; }
  const OperatorCommands& operator_commands() const { return operator_; }
  // The map is loaded or set before the loop runs (initialisation); goals come over the command
  // channel, and planning happens in the plan stage.
  planner::Navigation& navigation() { return navigation_; }
  const planner::Navigation& navigation() const { return navigation_; }
  const Config& config() const { return config_; }
  const InitHeap& init_heap() const { return init_heap_; }
  void clear_telemetry() { telemetry_.clear(); }
  // The last cycle's decision, as the flight recorder keeps it and a replay checks it.
  CycleDecision decision() const;
  const FlightRecorder& recorder() const { return recorder_; }
  // The devices as the stages see them (through the recorder's taps).
  const RobotIo& devices() const { return io_; }

 private:
  std::array<StageBinding, kStageCount> stage_bindings();

  const RobotIo& inner_io_;
  FlightRecorder recorder_;
  RecordingTaps taps_;
  const RobotIo& io_;  // the taps in front of inner_io_'s devices
  Config config_;
  InitHeap init_heap_;
  hal::EventLog events_;
  Supervisor supervisor_;
  Executive executive_;
  SensorSnapshot snapshot_;
  MotionTarget motion_target_;
  ControlStatus control_status_;
  TelemetryHistory telemetry_;
  planner::Navigation navigation_;
  perception::LaserPeople people_;
  MapFrame frame_;
  CommandChannel channel_;
  planner::SocialPlanner social_;
  SenseStage sense_;
  LegsStage legs_;
  PersonsStage persons_;
  GazeStage gaze_;
  TrackStage track_;
  AwarenessStage awareness_;
  LocaliseStage localise_;
  BeliefStage belief_;
  PlanStage plan_;
  ControlStage control_;
  ReportStage report_;
  OperatorCommands operator_;
};

}  // namespace socnav::firmware
