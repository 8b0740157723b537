// map_routes: how the firmware gets about on real maps. For each map it picks random start and goal
// pairs that a robot should manage (both ends at least --end-clearance from any obstacle, unknown
// space or the map's edge, and joined by a route that keeps --route-clearance all along), then
// drives the simulated robot from each start to its goal, nobody about. It prints per pair whether
// the goal was planned and reached, the wall contacts, and the driven length against the shortest
// route on the map's own pixels at that clearance; then a line per map. It exits 1 when a pair
// was not reached or touched a wall, 2 when it cannot run.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "cli.hpp"
#include "socnav/firmware/config_file.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/planner/pixel_regions.hpp"
#include "socnav/sim/sim_session.hpp"
#include "socnav/sim/trace_file.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;
namespace planner = socnav::planner;

constexpr CliOption kOptions[] = {
    {"maps", "A.yaml,B.yaml", "map_server maps to drive on, separated by commas"},
    {"pairs", "N", "start and goal pairs per map (default 20)"},
    {"seed", "S", "seed of the pair picker (default 1)"},
    {"end-clearance", "M", "least distance from each end to an obstacle, in metres (default 1.0)"},
    {"route-clearance", "M",
     "least distance from the robot's centre to an obstacle along some route joining the ends, in "
     "metres (default 0.3)"},
    {"min-distance", "M", "least straight-line distance between the ends, in metres (default 3)"},
    {"config", "FILE", "configuration (default: the built-in defaults)"},
    {"trace", "FILE",
     "write every cycle of every pair to FILE as JSON lines (run: the pair's index on its map)"},
};

// The map's pixels with their clearance, and the routes through those that keep a clearance.
class ClearRoutes {
 public:
  ClearRoutes(const planner::ObstacleMap& map, double route_clearance_m)
      : width_(map.width()), height_(map.height()), resolution_m_(map.resolution_m()) {
    map.clearance_m(clearance_);
    passable_.resize(clearance_.size());
    for (std::size_t k = 0; k < clearance_.size(); ++k)
      passable_[k] = clearance_[k] >= route_clearance_m;
    label_regions();
  }

  float clearance(std::size_t k) const { return clearance_[k]; }
  std::uint32_t region(std::size_t k) const { return region_[k]; }
  std::size_t pixels() const { return clearance_.size(); }
  std::uint32_t width() const { return width_; }

  // The shortest 8-connected route over the passable pixels, in metres (Dijkstra); infinity when
  // none.
  double shortest_m(std::size_t from, std::size_t to) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(pixels(), kInf);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    dist[from] = 0.0;
    open.push({0.0, from});
    while (!open.empty()) {
      const auto [d, k] = open.top();
      open.pop();
      if (d > dist[k]) continue;
      if (k == to) return d * resolution_m_;
      for_each_neighbour(k, [&](std::size_t n, double step) {
        if (passable_[n] && d + step < dist[n]) {
          dist[n] = d + step;
          open.push({dist[n], n});
        }
      });
    }
    return kInf;
  }

 private:
  template <typename Visit>
  void for_each_neighbour(std::size_t k, Visit&& visit) const {
    const long i = static_cast<long>(k % width_), j = static_cast<long>(k / width_);
    for (long dj = -1; dj <= 1; ++dj) {
      for (long di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const long ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= static_cast<long>(width_) || nj >= static_cast<long>(height_))
          continue;
        visit(static_cast<std::size_t>(nj) * width_ + static_cast<std::size_t>(ni),
              di != 0 && dj != 0 ? std::sqrt(2.0) : 1.0);
      }
    }
  }

  void label_regions() {
    std::vector<std::uint32_t> queue;
    (void)planner::label_pixel_regions(
        width_, height_, [this](std::size_t k) { return passable_[k]; }, region_, queue);
  }

  std::uint32_t width_, height_;
  double resolution_m_;
  std::vector<float> clearance_;
  std::vector<bool> passable_;
  std::vector<std::uint32_t> region_;  // 0: not passable
};

struct Pair {
  double start_x, start_y, goal_x, goal_y;
  double shortest_m;
};

// Pairs by rejection: an end is a uniformly drawn pixel with the end clearance; the goal must
// share the start's region of passable pixels and lie at least `min_distance_m` away.
std::vector<Pair> pick_pairs(const planner::ObstacleMap& map, const ClearRoutes& routes,
                             std::size_t wanted, double end_clearance_m, double min_distance_m,
                             hal::Random& rng) {
  std::vector<std::size_t> ends;
  for (std::size_t k = 0; k < routes.pixels(); ++k) {
    if (routes.clearance(k) >= end_clearance_m && routes.region(k) != 0) ends.push_back(k);
  }
  const auto x_of = [&](std::size_t k) {
    return map.origin_x_m() + (static_cast<double>(k % routes.width()) + 0.5) * map.resolution_m();
  };
  const auto y_of = [&](std::size_t k) {
    return map.origin_y_m() + (static_cast<double>(k / routes.width()) + 0.5) * map.resolution_m();
  };
  std::vector<Pair> pairs;
  for (std::size_t tries = 0; !ends.empty() && pairs.size() < wanted && tries < 100'000; ++tries) {
    const std::size_t a = ends[rng.next_u64() % ends.size()];
    const std::size_t b = ends[rng.next_u64() % ends.size()];
    if (routes.region(a) != routes.region(b)) continue;
    if (std::hypot(x_of(a) - x_of(b), y_of(a) - y_of(b)) < min_distance_m) continue;
    pairs.push_back({x_of(a), y_of(a), x_of(b), y_of(b), routes.shortest_m(a, b)});
  }
  return pairs;
}

fw::SimSession g_session;
fw::TraceFile g_trace;

}  // namespace

int main(int argc, char** argv) {
  Cli cli("map_routes", "Drives the simulated robot between random pairs on real maps.", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  std::uint64_t pairs_wanted = 0, seed = 0;
  double end_clearance = 0, route_clearance = 0, min_distance = 0;
  if (!cli.number("pairs", 20, 1, 1000, pairs_wanted) || !cli.number("seed", 1, 0, ~0ull, seed) ||
      !cli.real("end-clearance", 1.0, 0.0, 100.0, end_clearance) ||
      !cli.real("route-clearance", 0.3, 0.0, 100.0, route_clearance) ||
      !cli.real("min-distance", 3.0, 0.0, 1000.0, min_distance)) {
    return 2;
  }
  const char* maps = cli.text("maps", nullptr);
  if (maps == nullptr) {
    std::fprintf(stderr, "map_routes: --maps A.yaml[,B.yaml...] is needed\n");
    return 2;
  }
  fw::Config config;
  if (const char* path = cli.text("config", nullptr); path != nullptr) {
    auto loaded = fw::load_config_file(path);
    if (!loaded) {
      std::fprintf(stderr, "map_routes: %s\n", loaded.error().message.c_str());
      return 2;
    }
    config = loaded.value();
  }
  config.sim.render_camera = false;
  if (auto s = g_session.init(config); !s) {
    std::fprintf(stderr, "map_routes: %s\n", s.error().message.c_str());
    return 2;
  }
  const char* trace_path = cli.text("trace", nullptr);
  if (trace_path != nullptr) {
    if (auto opened = g_trace.open(trace_path, config.stage_table()); !opened) {
      std::fprintf(stderr, "map_routes: %s\n", opened.error().message.c_str());
      return 2;
    }
  }
  std::printf("map_routes: %" PRIu64
              " pairs a map, ends %.2f m clear, joined by a route %.2f m clear, at least %.1f m "
              "apart; seed %" PRIu64 "\n",
              pairs_wanted, end_clearance, route_clearance, min_distance, seed);
  hal::Random rng(seed);
  std::uint64_t all_pairs = 0, all_reached = 0, all_walls = 0;
  bool complete = true;
  std::string list(maps);
  for (std::size_t from = 0; from <= list.size();) {
    std::size_t to = list.find(',', from);
    if (to == std::string::npos) to = list.size();
    const std::string path = list.substr(from, to - from);
    from = to + 1;
    if (path.empty()) continue;
    auto loaded = g_session.load_map_file(path.c_str());
    if (!loaded) {
      std::fprintf(stderr, "map_routes: %s\n", loaded.error().message.c_str());
      return 2;
    }
    std::printf("\n%s\n  %s\n", path.c_str(), planner::describe_map(loaded.value()).c_str());
    const planner::ObstacleMap& map = g_session.firmware().navigation().map();
    const ClearRoutes routes(map, route_clearance);
    const std::vector<Pair> pairs =
        pick_pairs(map, routes, pairs_wanted, end_clearance, min_distance, rng);
    if (pairs.size() < pairs_wanted) {
      std::printf("  only %zu pairs found\n", pairs.size());
      complete = false;
    }
    std::printf("  %5s %-17s %-17s %-8s %5s %9s %9s %6s\n", "pair", "start", "goal", "reached",
                "walls", "driven_m", "shortest_m", "ratio");
    std::uint64_t reached = 0, walls = 0;
    double ratio_sum = 0, ratio_max = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Pair& p = pairs[k];
      hal::sim::ScenarioTemplate t;
      (void)t.name.assign("map");
      (void)t.map_file.assign(path.c_str());
      t.robot_start = {p.start_x, p.start_y,
                       std::atan2(p.goal_y - p.start_y, p.goal_x - p.start_x)};
      t.goal = {p.goal_x, p.goal_y};
      // The session's allowance, but over the shortest route rather than the straight line: a
      // pair on either side of a wall has a long way round (Willow Garage: 7.9 m apart, 30.4 m
      // by the corridors, cut off a metre short by a limit set by the straight line).
      t.time_limit_ns = static_cast<hal::TimeNs>(
          fw::route_time_limit_s(p.shortest_m, config.robot.max_speed_mps) * 1e9);
      auto scenario = g_session.scenario(t, seed + k);
      if (trace_path != nullptr) g_session.set_trace_sink(&g_trace, static_cast<std::uint32_t>(k));
      fw::SimRunResult result;
      char start[40], goal[40];
      std::snprintf(start, sizeof start, "(%.2f, %.2f)", p.start_x, p.start_y);
      std::snprintf(goal, sizeof goal, "(%.2f, %.2f)", p.goal_x, p.goal_y);
      hal::Status ran =
          scenario ? g_session.run(scenario.value(), seed + k, 0, result) : scenario.error();
      if (!ran) {
        std::printf("  %5zu %-17s %-17s %-8s %s\n", k, start, goal, "refused",
                    ran.error().message.c_str());
        continue;
      }
      const auto& m = result.metrics;
      const double ratio = m.path_length_m / p.shortest_m;
      reached += m.reached_goal ? 1 : 0;
      walls += m.wall_contacts;
      if (m.reached_goal) {
        ratio_sum += ratio;
        ratio_max = std::max(ratio_max, ratio);
      }
      std::printf("  %5zu %-17s %-17s %-8s %5u %9.2f %9.2f %6.3f\n", k, start, goal,
                  m.reached_goal ? "yes" : "no", m.wall_contacts, m.path_length_m, p.shortest_m,
                  ratio);
      std::fflush(stdout);
    }
    std::printf("  %s: reached %" PRIu64 "/%zu, wall contacts %" PRIu64
                ", driven/shortest mean %.3f, max %.3f (reached pairs)\n",
                path.c_str(), reached, pairs.size(), walls,
                reached > 0 ? ratio_sum / static_cast<double>(reached) : 0.0, ratio_max);
    all_pairs += pairs.size();
    all_reached += reached;
    all_walls += walls;
  }
  if (auto closed = g_trace.close(); !closed) {
    std::fprintf(stderr, "map_routes: %s\n", closed.error().message.c_str());
    return 2;
  }
  std::printf("\nmap_routes: reached %" PRIu64 "/%" PRIu64 ", wall contacts %" PRIu64 "\n",
              all_reached, all_pairs, all_walls);
  return complete && all_reached == all_pairs && all_walls == 0 ? 0 : 1;
}
