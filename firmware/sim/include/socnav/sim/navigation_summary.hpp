#pragma once
// The report's "navigation" block over a set of simulated runs: each figure summed or averaged
// from the runs' own (RunMetrics, from their traces). NaN (null in the JSON) where there is
// nothing to average.
#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "socnav/firmware/json_writer.hpp"
#include "socnav/firmware/report_file.hpp"
#include "socnav/sim/sim_session.hpp"

namespace socnav::firmware {

struct NavigationSummary {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t runs = 0;
  std::uint64_t reached_goal = 0;
  std::uint64_t timeouts = 0;           // runs that did not reach the goal in their time
  std::uint64_t collisions = 0;         // robot-person contacts
  std::uint64_t collisions_driven = 0;  // of those, the robot moving into the person
  std::uint64_t collisions_walker = 0;  // the rest: people walking into the robot
  std::uint64_t wall_contacts = 0;
  // Over the runs that reached the goal: navigation time in the paper's steps, in seconds.
  double steps_mean = kNone;
  double steps_std = kNone;
  double steps_min = kNone;
  double steps_max = kNone;
  double time_to_goal_mean_s = kNone;
  double path_length_mean_m = kNone;
  double wait_time_mean_s = kNone;  // standing still before the goal, per run
  // The paper's figure: the distance to the closest person while the planner chose Wait, by
  // that person's true awareness; the aware ones split by whether the robot knew it.
  double wait_distance_aware_mean_m = kNone;
  double wait_distance_non_aware_mean_m = kNone;
  double wait_distance_aware_known_mean_m = kNone;
  double wait_distance_aware_unknown_mean_m = kNone;
  // The least distance to anyone: the smallest over the runs, and the runs' mean.
  double min_person_distance_m = kNone;
  double min_person_distance_mean_m = kNone;
  // Each person's closest approach while they were unaware of the robot, over everyone.
  double closest_unaware_approach_mean_m = kNone;
  // The share of the runs' time with the nearest person (of any awareness, aware, unaware) in
  // the intimate, personal and social zones.
  std::array<double, kProxemicZones> proxemic_share{};
  std::array<double, kProxemicZones> proxemic_share_aware{};
  std::array<double, kProxemicZones> proxemic_share_unaware{};
  // The robot's G against the truth: the share of person-cycles where they agree, the people who
  // became aware and those of them the robot learnt it of, and the mean time that took.
  double awareness_agreement = kNone;
  std::uint64_t people_aware = 0;
  std::uint64_t people_aware_learnt = 0;
  double awareness_delay_mean_s = kNone;
  // Injected faults (scenario files): the time they were on, the contacts begun and the time the
  // robot moved meanwhile, and the supervisor's stops and recoveries by reason.
  double fault_time_s = 0.0;
  std::uint64_t fault_contacts = 0;
  double fault_moving_s = 0.0;
  std::array<std::uint64_t, kStopReasonCount> stops{};
  std::array<std::uint64_t, kStopReasonCount> recoveries{};
  // The pose the robot used against the truth over every cycle of every run, the raw odometry's
  // beside it, and the cycles the localiser had lost the robot.
  PoseError estimate_error;
  PoseError odometry_error;
  std::uint64_t lost_cycles = 0;
  std::uint64_t wrong_fix_cycles = 0;  // localised, yet more than 0.5 m from the truth
  // The runs in which the localiser found the robot, and the mean and largest time it took.
  std::uint64_t localised_runs = 0;
  double localised_at_mean_s = kNone;
  double localised_at_max_s = kNone;
};

NavigationSummary summarise(std::span<const SimRunResult> runs);
// The block's members into an object already open (the top-level "navigation" or a
// comparison's).
void write_navigation_members(const NavigationSummary& s, JsonWriter& json);
void write_navigation_json(const NavigationSummary& s, JsonWriter& json);
// The top-level "localisation" block: the pose's error and the raw odometry's.
void write_localisation_json(const NavigationSummary& s, JsonWriter& json);

// The navigation block as a section of the report file.
class NavigationSection final : public ReportSection {
 public:
  explicit NavigationSection(const NavigationSummary& summary) : summary_(summary) {}
  void write(JsonWriter& json) const override {
    write_navigation_json(summary_, json);
    write_localisation_json(summary_, json);
  }

 private:
  const NavigationSummary& summary_;
};

}  // namespace socnav::firmware
