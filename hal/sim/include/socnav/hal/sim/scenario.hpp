#pragma once
// A simulation scenario: the map, where the robot starts and wants to go, and who walks where.
// One run's: a scenario file's template draws one for each seed (scenario_template.hpp).
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/hal/sim/sim_person.hpp"
#include "socnav/hal/sim/sim_robot.hpp"
#include "socnav/hal/static_vector.hpp"

namespace socnav::hal::sim {

// A fault a scenario injects, for a while: the supervisor must stop the robot and let it go on
// once the fault clears.
enum class FaultKind : std::uint8_t {
  kLidarDropout,  // the lidar delivers no scans (connected, silent)
  kCameraFreeze,  // the camera delivers no frames and no people
  kCpuHog,        // something else takes the CPU: every reading of the loop's timing clock is
                  // later by `stolen_ms`, so the stages overrun and the cycle misses its deadline
  // The base's faults: through the CANopen link, at the simulated drives (in memory, the base
  // node plays dead for each).
  kBaseDriveFault,     // the left wheel's drive faults (EMCY 0x2310, over-current) until it ends
  kBaseHeartbeatLoss,  // the roll drive's frames stop: no heartbeat, no PDOs
  kBaseBusOff,         // the master's controller goes bus-off
};

struct ScenarioFault {
  FaultKind kind = FaultKind::kLidarDropout;
  double at_s = 0.0;
  double for_s = 0.0;
  double stolen_ms = 0.0;  // kCpuHog
  bool active_at(double t_s) const { return t_s >= at_s && t_s < at_s + for_s; }
};

struct Scenario {
  static constexpr std::size_t kMaxFaults = 8;
  static constexpr std::size_t kMaxPeople =
      32;  // a crowd replayed at its busiest (zara01: 20, hotel: 18)
  static constexpr std::size_t kMaxMapRows = 64;

  std::string_view name;
  // The map as rows of '#' and '.', top row first (built-in scenarios), or else as cells
  // (non-zero = wall, row 0 at the bottom) that outlive the scenario (maps loaded from files).
  StaticVector<std::string_view, kMaxMapRows> map_rows;
  std::span<const std::uint8_t> map_cells;
  std::uint32_t map_width = 0;
  std::uint32_t map_height = 0;
  double map_resolution_m = 0.75;
  double map_origin_x_m = 0.0;
  double map_origin_y_m = 0.0;
  RobotPose robot_start;
  Point2 goal;
  StaticVector<PersonSpec, kMaxPeople> people;
  TimeNs time_limit_ns = 120 * kNsPerS;
  // With a recorded crowd: the recording's time at the run's start (drawn), and its people are
  // added to `people` by the session that holds the recording.
  bool crowd = false;
  double crowd_start_s = 0.0;
  StaticVector<ScenarioFault, kMaxFaults> faults;
};

// A scenario on a map given as cells, with nobody in it: the robot's start and goal in metres.
Scenario make_map_scenario(std::span<const std::uint8_t> cells, std::uint32_t width,
                           std::uint32_t height, double resolution_m, double origin_x_m,
                           double origin_y_m, RobotPose start, Point2 goal, TimeNs time_limit_ns);

// Centre of grid cell (i, j) of a scenario map, in metres.
Point2 cell_centre(const Scenario& scenario, int i, int j);

}  // namespace socnav::hal::sim
