#include "socnav/firmware/operator_commands.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace socnav::firmware {

bool OperatorCommands::execute(const Command& command, hal::TimeNs now_ns, JsonWriter& reply,
                               hal::FixedString<256>& refusal) {
  switch (command.kind) {
    case CommandKind::kGoal:
      if (!set_goal(command, refusal)) return false;
      break;
    case CommandKind::kCancel:
      if (planner::goal_state(navigation_.state()) == planner::GoalState::kActive)
        navigation_.cancel();
      break;
    case CommandKind::kStop:
      supervisor_.set_operator_stop(true, now_ns);
      break;
    case CommandKind::kResume:
      supervisor_.set_operator_stop(false, now_ns);
      break;
    case CommandKind::kSetPose:
      if (!set_pose(command, refusal)) return false;
      break;
    case CommandKind::kRecord:
      ++record_requests_;  // the program writes it between cycles
      break;
    case CommandKind::kLocalise:
      if (localise_ == nullptr || !localise_->status().active) {
        refusal.assign("localise: localisation is off, or there is no map");
        return false;
      }
      localise_->request_global();
      break;
    case CommandKind::kStatus:
    case CommandKind::kWatch:
      break;  // the channel answers these itself
  }
  reply.value("goal_state", to_string(planner::goal_state(navigation_.state())));
  return true;
}

bool OperatorCommands::set_goal(const Command& command, hal::FixedString<256>& refusal) {
  if (!frame_.anchored()) {
    refusal.assign("no pose yet: the base has sent no odometry");
    return false;
  }
  if (view_.localise != nullptr &&
      view_.localise->status().health == planner::LocaliserHealth::kLost) {
    refusal.assign("localisation lost: the robot does not know where it is on the map (set_pose)");
    return false;
  }
  const hal::Odometry& pose = view_.snapshot->odometry;
  hal::Status checked = navigation_.check_goal(command.x_m, command.y_m, pose.x_m, pose.y_m);
  if (checked) checked = navigation_.set_goal(command.x_m, command.y_m);
  if (!checked) {
    refusal.assign(checked.error().message.view());
    return false;
  }
  goal_yaw_rad_ = command.yaw_rad;
  goal_has_yaw_ = command.has_yaw;
  return true;
}

bool OperatorCommands::set_pose(const Command& command, hal::FixedString<256>& refusal) {
  if (view_.snapshot->status.last_odometry_ns < 0) {
    refusal.assign("no odometry yet to carry the pose from");
    return false;
  }
  if (hal::Status free = navigation_.check_free(command.x_m, command.y_m); !free) {
    refusal.format("set_pose: %s", free.error().message.c_str());
    return false;
  }
  frame_.anchor({command.x_m, command.y_m, command.yaw_rad}, view_.snapshot->odometry_raw,
                PoseSource::kCommand);
  return true;
}

const char* OperatorCommands::action() const {
  if (navigation_.state() != planner::NavigationState::kFollowing) return "hold";
  if (!view_.social) return "follow";
  return to_string(view_.plan->last_decision().action);
}

void OperatorCommands::write_status(JsonWriter& out, hal::TimeNs now_ns) const {
  const SensorSnapshot& s = *view_.snapshot;
  out.value("time_s", hal::ns_to_s(now_ns));
  out.begin_object("pose");
  out.value("x", s.odometry.x_m);
  out.value("y", s.odometry.y_m);
  out.value("yaw", s.odometry.yaw_rad);
  out.end_object();
  out.value("frame", "map");
  out.value("pose_source", to_string(frame_.source()));
  if (view_.localise != nullptr && view_.localise->status().active) {
    const LocalisationStatus& l = view_.localise->status();
    out.begin_object("localisation");
    out.value("health", planner::to_string(l.health));
    out.value("position_std_m", l.position_std_m);
    out.value("heading_std_rad", l.heading_std_rad);
    out.value("scan_match", l.match_share);
    out.value("particles", l.particles);
    out.value("search", planner::to_string(l.search));
    out.end_object();
  }
  out.value("goal_state", to_string(planner::goal_state(navigation_.state())));
  if (navigation_.state() == planner::NavigationState::kNoMap ||
      navigation_.state() == planner::NavigationState::kIdle) {
    out.null("goal");
  } else {
    out.begin_object("goal");
    out.value("x", navigation_.goal_x_m());
    out.value("y", navigation_.goal_y_m());
    if (goal_has_yaw_) out.value("yaw", goal_yaw_rad_);
    out.end_object();
  }
  out.value("action", action());
  const hal::VelocityCommand& cmd = view_.control->command;
  out.begin_object("command");
  out.value("vx", static_cast<double>(cmd.vx_mps));
  out.value("wz", static_cast<double>(cmd.wz_radps));
  out.end_object();

  // The confirmed tracks, nearest first, with their awareness G (+1 aware, -1 not).
  std::array<const perception::Track*, perception::PersonTracker::kMaxTracks> tracks{};
  std::size_t n = 0;
  for (const perception::Track& t : view_.people->tracker().tracks()) {
    if (t.confirmed && n < tracks.size()) tracks[n++] = &t;
  }
  const auto distance = [&](const perception::Track* t) {
    return std::hypot(t->state(0) - s.odometry.x_m, t->state(1) - s.odometry.y_m);
  };
  std::sort(tracks.begin(), tracks.begin() + static_cast<std::ptrdiff_t>(n),
            [&](const perception::Track* a, const perception::Track* b) {
              return distance(a) < distance(b);
            });
  out.begin_array("people");
  for (std::size_t k = 0; k < n && k < kMaxPeopleListed; ++k) {
    const perception::Track& t = *tracks[k];
    out.begin_object();
    out.value("id", t.id);
    out.value("x", t.state(0));
    out.value("y", t.state(1));
    out.value("G", view_.awareness->integrator().awareness(t.id));
    out.end_object();
  }
  out.end_array();

  out.begin_object("supervisor");
  out.value("motion_allowed", supervisor_.motion_allowed());
  out.begin_array("stops");
  for (std::size_t r = 0; r < kStopReasonCount; ++r) {
    if (supervisor_.active(static_cast<StopReason>(r)))
      out.value({}, to_string(static_cast<StopReason>(r)));
  }
  out.end_array();
  out.end_object();
  const LoopStats& loop = view_.executive->loop_stats();
  out.value("cycles", loop.cycles);
  out.value("deadline_misses", loop.deadline_misses);
  write_command_counters(view_.channel->counters(), out);
}

}  // namespace socnav::firmware
