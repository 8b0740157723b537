#pragma once
// One cycle of a simulated run, as the trace records it: the world's truth (the robot, each
// person and their true awareness), what the robot made of it (its tracks and their G), what it
// did (the planner's action), and what followed in the world step after it (contacts, the goal).
// Every navigation figure is a function of a run's trace (run_metrics.hpp), and socnav_sim
// --trace writes it as JSON lines, so that anyone can recompute them.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "socnav/firmware/stage_table.hpp"
#include "socnav/hal/sim/scenario.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/perception/person_tracker.hpp"
#include "socnav/planner/social_decision.hpp"

namespace socnav::firmware {

// The planner's action in a cycle: the social planner's, Go when following the path without it,
// none (idle) with no path to follow (no goal yet, the goal reached, or no way to it).
using TraceAction = std::optional<planner::SocialAction>;
const char* to_string(const TraceAction& action);

struct TracePerson {
  // The scenario's index, or for a replayed person kRecordedIdBase + their id in the recording.
  static constexpr std::uint32_t kRecordedIdBase = 1000;
  std::uint32_t id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  bool aware_true = false;  // the world's truth (SimPerson::aware)
  // The robot's G for them: its confirmed track nearest the person (within a cell) has G = +1.
  bool aware_est = false;
  bool tracked = false;  // a confirmed track lies within a cell of them
};

struct TraceTrack {
  std::uint32_t id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  bool aware = false;  // the robot's G = +1
};

struct TraceCycle {
  std::string_view planner = "default";  // the variant run (socnav_sim --compare)
  std::uint32_t run = 0;
  std::uint64_t seed = 0;
  std::uint64_t cycle = 0;
  double t_s = 0.0;  // world time at the end of the cycle's world step
  // The robot at t_s (world frame), and its forward speed.
  double robot_x_m = 0.0;
  double robot_y_m = 0.0;
  double robot_yaw_rad = 0.0;
  double robot_speed_mps = 0.0;
  // Where the robot stood as the cycle read its sensors (the world frame), where it believed it
  // stood (the pose its stages used), and where its raw odometry, carried from the start, would
  // have put it.
  double cycle_truth_x_m = 0.0;
  double cycle_truth_y_m = 0.0;
  double cycle_truth_yaw_rad = 0.0;
  double estimate_x_m = 0.0;
  double estimate_y_m = 0.0;
  double estimate_yaw_rad = 0.0;
  double odometry_x_m = 0.0;
  double odometry_y_m = 0.0;
  double odometry_yaw_rad = 0.0;
  bool localisation_lost = false;
  bool localised = false;      // the localiser's health said so
  bool pose_known = false;     // the base has sent odometry this run: the estimate means something
  TraceAction action;          // chosen at the cycle's start, acted on in the step
  bool motion_allowed = true;  // the supervisor's word this cycle
  bool held_by_field = false;  // the protective field held a Go
  bool fault_active = false;   // a fault the scenario injects is on
  // In the world step after the cycle: contacts begun (the robot moving into the person, or the
  // person walking into the robot), wall contacts, and whether the goal has been reached by t_s.
  std::uint32_t contacts_robot = 0;
  std::uint32_t contacts_walker = 0;
  std::uint32_t wall_contacts = 0;
  bool reached_goal = false;
  hal::StaticVector<TracePerson, hal::sim::Scenario::kMaxPeople> people;
  hal::StaticVector<TraceTrack, perception::PersonTracker::kMaxTracks> tracks;
  std::array<std::uint32_t, kStageCount> stage_us{};  // each stage's time this cycle (0: not run)
};

}  // namespace socnav::firmware
