#pragma once
// What the operator's commands do to the robot, and what its status says. Goals are checked
// before they are taken (on the map, clear of obstacles, reachable from where the robot stands):
// a goal refused leaves the robot as it was. Stop holds the base through the supervisor until
// resume; set_pose re-anchors the map frame. Runs inside the sense stage: fixed memory.
#include "socnav/firmware/command_channel.hpp"
#include "socnav/firmware/executive.hpp"
#include "socnav/firmware/localise_stage.hpp"
#include "socnav/firmware/map_frame.hpp"
#include "socnav/firmware/sensor_snapshot.hpp"
#include "socnav/firmware/stages.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/planner/navigation.hpp"

namespace socnav::firmware {

struct OperatorView {
  const SensorSnapshot* snapshot = nullptr;
  const PlanStage* plan = nullptr;
  const ControlStatus* control = nullptr;
  const perception::LaserPeople* people = nullptr;
  const AwarenessStage* awareness = nullptr;
  const Executive* executive = nullptr;
  const CommandChannel* channel = nullptr;
  bool social = false;
  const LocaliseStage* localise = nullptr;  // none: no localisation to report or wait for
};

class OperatorCommands final : public CommandTarget {
 public:
  // The most people a status lists (the nearest first): keeps it within one reply.
  static constexpr std::size_t kMaxPeopleListed = 24;

  OperatorCommands(planner::Navigation& navigation, Supervisor& supervisor, MapFrame& frame,
                   const OperatorView& view)
      : navigation_(navigation), supervisor_(supervisor), frame_(frame), view_(view) {}

  bool execute(const Command& command, hal::TimeNs now_ns, JsonWriter& reply,
               hal::FixedString<256>& refusal) override;
  void write_status(JsonWriter& out, hal::TimeNs now_ns) const override;

  void set_social(bool social) { view_.social = social; }
  // How many times the operator asked for the flight recording to be written.
  std::uint64_t record_requests() const { return record_requests_; }
  // Where `localise` asks for global localisation (none: the command is refused).
  void set_localise_stage(LocaliseStage* stage) { localise_ = stage; }
  void reset() {
    goal_yaw_rad_ = 0.0;
    goal_has_yaw_ = false;
  }

 private:
  bool set_goal(const Command& command, hal::FixedString<256>& refusal);
  bool set_pose(const Command& command, hal::FixedString<256>& refusal);
  const char* action() const;

  planner::Navigation& navigation_;
  Supervisor& supervisor_;
  MapFrame& frame_;
  OperatorView view_;
  // The goal's heading, when one was given: reported; the follower arrives along the path's last
  // move and does not turn to it yet.
  double goal_yaw_rad_ = 0.0;
  bool goal_has_yaw_ = false;
  std::uint64_t record_requests_ = 0;
  LocaliseStage* localise_ = nullptr;
};

}  // namespace socnav::firmware
