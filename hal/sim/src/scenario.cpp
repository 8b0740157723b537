#include "socnav/hal/sim/scenario.hpp"

#include <cmath>
#include <numbers>

#include "socnav/hal/random.hpp"

namespace socnav::hal::sim {
namespace {

// The paper's evaluation grid (section IV-C): 10 x 10 cells of 0.75 m, top row first. The wall
// at column 6 (open at its top) and the two shelves make the shortest 8-connected, corner-safe
// path from cell (0,1) to cell (7,7) 14 moves long, the paper's "14 movements".
constexpr std::string_view kPaperMap[] = {
    "..........",  // y = 9
    "..........",  // y = 8
    "......#...",  // y = 7
    "......#...",  // y = 6
    "...####...",  // y = 5
    "......#...",  // y = 4
    "###...#...",  // y = 3
    "......#...",  // y = 2
    "......#...",  // y = 1
    "......#...",  // y = 0
};
constexpr double kPaperCellM = 0.75;
constexpr int kPaperStart[2] = {0, 1};
constexpr int kPaperGoal[2] = {7, 7};

constexpr double kMinWalkSpeedMps = 0.4;
constexpr double kMaxWalkSpeedMps = 0.8;

void fill_map(Scenario& s) {
  for (std::string_view row : kPaperMap) (void)s.map_rows.try_push_back(row);
  s.map_resolution_m = kPaperCellM;
}

Scenario paper_base(std::string_view name) {
  Scenario s;
  s.name = name;
  fill_map(s);
  const Point2 start = cell_centre(s, kPaperStart[0], kPaperStart[1]);
  s.robot_start = RobotPose{start.x_m, start.y_m, 0.0};
  s.goal = cell_centre(s, kPaperGoal[0], kPaperGoal[1]);
  s.time_limit_ns = 120 * kNsPerS;
  return s;
}

void add_paper_people(Scenario& s, std::uint64_t seed) {
  Random rng(seed);
  const int count = rng.bernoulli(0.5) ? 4 : 3;
  // Starting cells near the goal, free of walls.
  constexpr int kStarts[4][2] = {{8, 9}, {8, 6}, {9, 8}, {7, 9}};
  for (int k = 0; k < count; ++k) {
    PersonSpec p;
    p.start = cell_centre(s, kStarts[k][0], kStarts[k][1]);
    p.speed_mps = rng.uniform(kMinWalkSpeedMps, kMaxWalkSpeedMps);
    p.looks_at_robot = rng.bernoulli(0.5);
    if (k == 0) {
      // The predefined path: along the top corridor the robot must use, and back.
      p.mode = WalkMode::kWaypoints;
      p.loop_waypoints = true;
      (void)p.waypoints.try_push_back(cell_centre(s, 2, 8));
      (void)p.waypoints.try_push_back(cell_centre(s, 2, 9));
      (void)p.waypoints.try_push_back(cell_centre(s, 8, 9));
    } else {
      p.mode = WalkMode::kRandom;
    }
    (void)s.people.try_push_back(p);
  }
}

}  // namespace

Point2 cell_centre(const Scenario& scenario, int i, int j) {
  return {scenario.map_origin_x_m + (i + 0.5) * scenario.map_resolution_m,
          scenario.map_origin_y_m + (j + 0.5) * scenario.map_resolution_m};
}

Scenario make_map_scenario(std::span<const std::uint8_t> cells, std::uint32_t width,
                           std::uint32_t height, double resolution_m, double origin_x_m,
                           double origin_y_m, RobotPose start, Point2 goal, TimeNs time_limit_ns) {
  Scenario s;
  s.name = "map";
  s.map_cells = cells;
  s.map_width = width;
  s.map_height = height;
  s.map_resolution_m = resolution_m;
  s.map_origin_x_m = origin_x_m;
  s.map_origin_y_m = origin_y_m;
  s.robot_start = start;
  s.goal = goal;
  s.time_limit_ns = time_limit_ns;
  return s;
}

Result<Scenario> make_scenario(std::string_view name, std::uint64_t seed) {
  if (name == "paper") {
    Scenario s = paper_base("paper");
    add_paper_people(s, seed);
    return s;
  }
  if (name == "empty") return paper_base("empty");
  return Error::make(ErrorCode::kNotFound, "unknown scenario '%.*s' (known: paper, empty)",
                     static_cast<int>(name.size()), name.data());
}

}  // namespace socnav::hal::sim
