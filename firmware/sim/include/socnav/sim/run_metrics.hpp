#pragma once
// The navigation figures of one run, each a function of the run's trace (run_trace.hpp) alone:
// RunMeter folds the cycles in as they come (no storage), measure_run() folds a whole trace.
// Distances are centre to centre, robot to person. A run's figures stop at the cycle that reaches
// the goal; a run that never reaches it is a timeout. trace_metrics.py computes the same from a
// --trace file.
#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "socnav/hal/sim/scenario.hpp"
#include "socnav/hal/static_vector.hpp"
#include "socnav/sim/pose_error.hpp"
#include "socnav/sim/run_trace.hpp"
#include "socnav/sim/wait_distance.hpp"

namespace socnav::firmware {

// The proxemic zones (Hall 1966), by the distance to the nearest person.
enum class ProxemicZone : std::uint8_t { kIntimate, kPersonal, kSocial, kPublic };
inline constexpr int kProxemicZones = 3;  // public space is not counted
inline constexpr double kIntimateM = 0.45;
inline constexpr double kPersonalM = 1.2;
inline constexpr double kSocialM = 3.6;
ProxemicZone proxemic_zone(double distance_m);

// The seconds spent with the nearest person in each zone.
struct ZoneTime {
  std::array<double, kProxemicZones> seconds{};
  void add(double distance_m, double dt_s);
  void add(const ZoneTime& other);
};

struct MetricsSettings {
  // One of the paper's steps: a planning cell at full speed (0.75 m / 0.22 m/s).
  double step_s = 0.75 / 0.22;
  double standing_mps = 0.02;  // slower than this the robot is waiting
};

struct RunMetrics {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  std::uint64_t cycles = 0;  // up to and with the one that reached the goal
  double time_s = 0.0;       // the time those cycles cover
  bool reached_goal = false;
  double time_to_goal_s = kNone;
  double steps_to_goal = kNone;
  double path_length_m = 0.0;
  std::uint32_t collisions_robot = 0;   // contacts the robot drove into
  std::uint32_t collisions_walker = 0;  // people walking into it (it stood, or moved away)
  std::uint32_t wall_contacts = 0;
  double min_person_distance_m = kNone;  // NaN: nobody about
  double wait_time_s = 0.0;              // standing still before the goal
  // The pose the robot used against the truth, and the raw odometry's, each cycle; the cycles
  // the localiser had lost the robot.
  PoseError estimate_error;
  PoseError odometry_error;
  std::uint64_t lost_cycles = 0;
  // The first time the localiser said localised with the pose within kFoundM of the truth (NaN:
  // never): after a global start, the time it took to find the robot.
  static constexpr double kFoundM = 0.3;
  double localised_at_s = kNone;
  // Cycles the localiser said localised with the pose more than kWrongFixM from the truth: a
  // wrong place trusted, which the planner then drives on.
  static constexpr double kWrongFixM = 0.5;
  std::uint64_t wrong_fix_cycles = 0;
  // While an injected fault was on: the time, the contacts begun, and the time the robot moved.
  double fault_time_s = 0.0;
  std::uint32_t fault_contacts = 0;
  double fault_moving_s = 0.0;
  // The paper's figure: while the social planner chose Wait, the distance to the closest person,
  // by that person's true awareness; aware_known: of those, the cycles the robot's G said so too.
  WaitDistance wait_aware;
  WaitDistance wait_non_aware;
  WaitDistance wait_aware_known;
  // Time with the nearest person (of any awareness, aware, unaware) in each zone.
  ZoneTime zone_any;
  ZoneTime zone_aware;
  ZoneTime zone_unaware;
  // For each person, the robot's closest approach while they were unaware of it; the mean over
  // the people who were unaware at some time in the run.
  std::uint32_t people_unaware = 0;
  double closest_unaware_sum_m = 0.0;
  double closest_unaware_mean_m() const {
    return people_unaware > 0 ? closest_unaware_sum_m / people_unaware : kNone;
  }
  // The robot's G against the truth, each cycle for each person: agreements, the people whose
  // true G turned +1, those of them the robot's followed, and the time that took.
  std::uint64_t awareness_person_cycles = 0;
  std::uint64_t awareness_agreements = 0;
  std::uint32_t people_aware = 0;
  std::uint32_t people_aware_learnt = 0;
  double awareness_delay_sum_s = 0.0;
};

class RunMeter {
 public:
  explicit RunMeter(const MetricsSettings& settings = {}) : settings_(settings) {}
  void add(const TraceCycle& cycle);
  // The figures so far (the closest approaches folded in).
  RunMetrics result() const;

 private:
  MetricsSettings settings_;
  RunMetrics m_;
  bool started_ = false;
  bool done_ = false;
  double last_t_s_ = 0.0;
  double last_x_m_ = 0.0;
  double last_y_m_ = 0.0;
  // Each person met in the run (a replayed crowd brings many more than are about at once).
  struct Person {
    std::uint32_t id = 0;
    double closest_unaware_m = std::numeric_limits<double>::infinity();
    double aware_since_s = -1.0;
    bool learnt = false;
  };
  static constexpr std::size_t kMaxPeopleMet = 512;
  hal::StaticVector<Person, kMaxPeopleMet> met_;
  Person* person(std::uint32_t id);  // null when more than kMaxPeopleMet were met
};

RunMetrics measure_run(std::span<const TraceCycle> trace, const MetricsSettings& settings = {});

}  // namespace socnav::firmware
