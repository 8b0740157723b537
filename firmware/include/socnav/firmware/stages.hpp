#pragma once
// The stages this firmware runs so far. Each is a StageHook the executive calls by the table.
#include "socnav/firmware/base_io_report.hpp"
#include "socnav/firmware/command_channel.hpp"
#include "socnav/firmware/control_status.hpp"
#include "socnav/firmware/map_frame.hpp"
#include "socnav/firmware/motion_target.hpp"
#include "socnav/firmware/people_stages.hpp"
#include "socnav/firmware/protective_field.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/firmware/telemetry.hpp"
#include "socnav/hal/hsr.hpp"
#include "socnav/planner/navigation.hpp"
#include "socnav/planner/social_planner.hpp"

namespace socnav::firmware {

// How the sense stage reads the camera's people: where the camera and lidar sit on the base, and
// how old the people may be.
struct SenseConfig {
  perception::Pose2 camera_mount;
  perception::Pose2 lidar_mount;
  std::uint32_t camera_timeout_ms = 500;  // supervisor.camera_timeout_ms
};

// sense: copies the latest complete scan, frame, camera people and odometry out of the drivers
// (non-blocking), carries the odometry into the map frame (anchored at the initial pose on its
// first reading), then services the command channel.
class SenseStage final : public StageHook {
 public:
  SenseStage(const RobotIo& io, SensorSnapshot& snapshot, MapFrame& frame, CommandChannel& channel,
             CommandTarget& commands)
      : io_(io), snapshot_(snapshot), frame_(frame), channel_(channel), commands_(commands) {}
  void configure(const SenseConfig& config) { config_ = config; }
  // Where the robot stands on the map when the base's first odometry arrives.
  void set_initial_pose(const MapPose& pose) { initial_pose_ = pose; }
  void run(const CycleContext& ctx) override;
  const CallTimes& base_reads() const { return base_reads_; }

 private:
  void read_people(hal::TimeNs now_ns);

  CallTimes base_reads_;
  const RobotIo& io_;
  SensorSnapshot& snapshot_;
  MapFrame& frame_;
  CommandChannel& channel_;
  CommandTarget& commands_;
  SenseConfig config_;
  MapPose initial_pose_;
};

// belief: the social planner's scenarios from this cycle's tracks and awareness.
class BeliefStage final : public StageHook {
 public:
  BeliefStage(const SensorSnapshot& snapshot, const planner::Navigation& navigation,
              const perception::LaserPeople& people, const AwarenessStage& awareness,
              planner::SocialPlanner& social)
      : snapshot_(snapshot),
        navigation_(navigation),
        people_(people),
        awareness_(awareness),
        social_(social) {}
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  const planner::Navigation& navigation_;
  const perception::LaserPeople& people_;
  const AwarenessStage& awareness_;
  planner::SocialPlanner& social_;
  // The confirmed tracks as the planner's people: perception/ and planner/ do not include each
  // other, firmware/ maps one into the other.
  std::array<planner::PersonReport, perception::PersonTracker::kMaxTracks> reports_{};
  static_assert(perception::PersonTracker::kMaxTracks <= planner::SocialPlanner::kMaxTrackedPeople,
                "the planner looks through every track");
};

// plan: plans the global path when a new goal arrives; then, each cycle, the social planner
// chooses Go (follow the path), Wait (hold) or Avoid (replan round the people, then go) with
// what is left of the cycle minus the margin. Without the social planner: follow the path.
class PlanStage final : public StageHook {
 public:
  PlanStage(const SensorSnapshot& snapshot, const ControlStatus& control,
            planner::Navigation& navigation, MotionTarget& target, hal::EventLog& events,
            planner::SocialPlanner& social, const perception::LaserPeople& people,
            const AwarenessStage& awareness)
      : snapshot_(snapshot),
        control_(control),
        navigation_(navigation),
        target_(target),
        events_(events),
        social_(social),
        people_(people),
        awareness_(awareness) {}
  // The search ends at the earlier of the cycle's deadline less `margin_ns` and the stage's
  // own `budget_ns` (less a millisecond for an Avoid replan and the target).
  void configure(bool social, hal::TimeNs margin_ns, hal::TimeNs budget_ns) {
    social_enabled_ = social;
    margin_ns_ = margin_ns;
    budget_ns_ = budget_ns;
  }
  // The clock the search reads: the timing clock itself, not the flight recorder's tap in front
  // of it (a search reads it thousands of times; the recording keeps where the deadline cut the
  // search instead, in the cycle's decision).
  void set_search_clock(const hal::Clock* clock) { search_clock_ = clock; }
  // A replay: this cycle's search, if there is one, stops at `cut` without reading a clock.
  void replay_search(const planner::despot::SearchCut& cut) {
    replay_cut_ = cut;
    replaying_ = true;
  }
  void run(const CycleContext& ctx) override;
  const planner::SocialDecision& last_decision() const { return decision_; }
  std::uint64_t decisions(planner::SocialAction a) const { return counts_[static_cast<int>(a)]; }
  std::uint64_t trials_total() const { return trials_total_; }
  std::uint32_t trials_min() const { return trials_min_; }
  std::uint32_t trials_max() const { return trials_max_; }
  std::uint64_t deadline_cuts() const { return deadline_cuts_; }
  std::uint64_t walker_guard_holds() const { return walker_guard_holds_; }
  std::uint64_t passage_goes() const { return passage_goes_; }
  void reset() {
    decision_ = planner::SocialDecision{};
    counts_ = {};
    trials_total_ = deadline_cuts_ = walker_guard_holds_ = passage_goes_ = 0;
    trials_min_ = UINT32_MAX;
    trials_max_ = 0;
  }

 private:
  bool avoid(const CycleContext& ctx);

  const hal::Clock* search_clock_ = nullptr;  // null: the cycle's timing clock
  planner::despot::SearchCut replay_cut_;
  bool replaying_ = false;
  const SensorSnapshot& snapshot_;
  const ControlStatus& control_;  // last cycle's
  planner::Navigation& navigation_;
  MotionTarget& target_;
  hal::EventLog& events_;
  planner::SocialPlanner& social_;
  const perception::LaserPeople& people_;
  const AwarenessStage& awareness_;
  bool social_enabled_ = false;
  hal::TimeNs margin_ns_ = 0;
  hal::TimeNs budget_ns_ = 0;
  planner::SocialDecision decision_;
  std::array<std::uint64_t, planner::kSocialActionCount> counts_{};
  std::uint64_t trials_total_ = 0;
  std::uint32_t trials_min_ = UINT32_MAX;
  std::uint32_t trials_max_ = 0;
  std::uint64_t deadline_cuts_ = 0;
  std::uint64_t walker_guard_holds_ = 0;
  std::uint64_t passage_goes_ = 0;
};

// control: asks the supervisor whether motion is allowed, runs the path follower when the plan
// says go, clamps to the robot's limits and commands the base every cycle (the base's watchdog
// stops it if commands stop).
class ControlStage final : public StageHook {
 public:
  struct Limits {
    float max_speed_mps = static_cast<float>(hal::hsr::kMaxSpeedMps);
    float max_yaw_rate_radps = static_cast<float>(hal::hsr::kMaxYawRateRadps);
  };

  ControlStage(const RobotIo& io, const SensorSnapshot& snapshot, const MotionTarget& target,
               planner::Navigation& navigation, Supervisor& supervisor, ControlStatus& status)
      : io_(io),
        snapshot_(snapshot),
        target_(target),
        navigation_(navigation),
        supervisor_(supervisor),
        status_(status) {}
  void set_limits(const Limits& limits) { limits_ = limits; }
  void set_protective_field(const ProtectiveFieldConfig& field,
                            const perception::Pose2& lidar_mount) {
    field_ = field;
    lidar_mount_ = lidar_mount;
  }
  void run(const CycleContext& ctx) override;

  // Cycles in which the protective field held the base against the planner's Go (or give-way).
  std::uint64_t protective_stops() const { return protective_stops_; }
  const CallTimes& base_commands() const { return base_commands_; }
  void reset() { protective_stops_ = 0; }

 private:
  // The give-way step as the base's body-frame command, stopped by the protective field laid
  // along it.
  hal::VelocityCommand give_way_command(hal::TimeNs now_ns);

  CallTimes base_commands_;
  const RobotIo& io_;
  const SensorSnapshot& snapshot_;
  const MotionTarget& target_;
  planner::Navigation& navigation_;
  Supervisor& supervisor_;
  ControlStatus& status_;
  Limits limits_;
  ProtectiveFieldConfig field_;
  perception::Pose2 lidar_mount_;
  std::uint64_t protective_stops_ = 0;
};

// report: appends the cycle's state to the telemetry history and sends the command channel's
// telemetry when it is due.
class ReportStage final : public StageHook {
 public:
  ReportStage(const SensorSnapshot& snapshot, const ControlStatus& control,
              TelemetryHistory& history, CommandChannel& channel, const CommandTarget& status)
      : snapshot_(snapshot),
        control_(control),
        history_(history),
        channel_(channel),
        status_(status) {}
  void run(const CycleContext& ctx) override;

 private:
  const SensorSnapshot& snapshot_;
  const ControlStatus& control_;
  TelemetryHistory& history_;
  CommandChannel& channel_;
  const CommandTarget& status_;
};

}  // namespace socnav::firmware
