#pragma once
// A simulation scenario: the map, where the robot starts and wants to go, and who walks where.
// Built-in scenarios are made from a name and a seed; the seed draws everything random in them
// (how many people, their gaze, where the wanderers head), so a run repeats exactly.
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/hal/result.hpp"
#include "socnav/hal/sim/sim_person.hpp"
#include "socnav/hal/sim/sim_robot.hpp"
#include "socnav/hal/static_vector.hpp"

namespace socnav::hal::sim {

struct Scenario {
  static constexpr std::size_t kMaxPeople = 16;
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
};

// Names accepted by make_scenario, for help texts.
inline constexpr std::string_view kScenarioNames[] = {"paper", "empty"};

// "paper": the set-up of the paper's evaluation. A 10 x 10 grid of 0.75 m cells whose walls make
//   the free path from cell (0,1) to cell (7,7) 14 moves long; 3 or 4 pedestrians start near the
//   goal, the first walks a predefined path across the robot's, the others wander at random; each
//   looks at the robot or not, drawn per run and held constant.
// "empty": the same map with nobody in it.
Result<Scenario> make_scenario(std::string_view name, std::uint64_t seed);

// A scenario on a map given as cells, with nobody in it: the robot's start and goal in metres.
Scenario make_map_scenario(std::span<const std::uint8_t> cells, std::uint32_t width,
                           std::uint32_t height, double resolution_m, double origin_x_m,
                           double origin_y_m, RobotPose start, Point2 goal, TimeNs time_limit_ns);

// Centre of grid cell (i, j) of a scenario map, in metres.
Point2 cell_centre(const Scenario& scenario, int i, int j);

}  // namespace socnav::hal::sim
