// The global planner against a plain Dijkstra on the same grids, and the replans.
//   build/host-release/tests/bench/planner_bench
// Both planners compute the cost-to-go of every cell to one goal over the same moves; the MDP
// planner also extracts the policy and checks the Bellman residual (Algorithm 1's test).
#include <benchmark/benchmark.h>

#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "socnav/hal/random.hpp"
#include "socnav/planner/grid_path.hpp"
#include "socnav/planner/local_replanner.hpp"
#include "socnav/planner/map_loader.hpp"
#include "socnav/planner/mdp_planner.hpp"

namespace {

using namespace socnav::planner;

MdpPlanner& planner() {
  static auto mdp = std::make_unique<MdpPlanner>();
  return *mdp;
}

struct Fixture {
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();
  GridCell goal;
};

// A side x side grid with 20 % of the cells occupied; the goal in a free cell near the centre.
Fixture& synthetic(std::uint32_t side) {
  static std::unique_ptr<Fixture> fixtures[2];
  std::unique_ptr<Fixture>& f = fixtures[side > 512 ? 1 : 0];
  if (!f) {
    f = std::make_unique<Fixture>();
    socnav::hal::Random rng(side);
    std::vector<std::uint8_t> cells(std::size_t{side} * side);
    for (auto& c : cells) c = rng.bernoulli(0.2) ? 1 : 0;
    const std::uint32_t centre = side / 2 * side + side / 2;
    cells[centre] = 0;
    (void)f->grid->assign(side, side, 0.75, 0.0, 0.0, cells);
    f->goal = f->grid->cell_of(centre);
  }
  return *f;
}

// A shared map at a planning resolution; the goal at the free cell nearest the grid's centre.
Fixture& shared_map(const std::string& name, double resolution_m) {
  static std::vector<std::pair<std::string, std::unique_ptr<Fixture>>> cache;
  const std::string key = name + "@" + std::to_string(resolution_m);
  for (auto& [k, f] : cache) {
    if (k == key) return *f;
  }
  auto f = std::make_unique<Fixture>();
  MapLoadOptions options;
  options.planning_resolution_m = resolution_m;
  const std::string path = std::string(SOCNAV_SOURCE_DIR) + "/tests/data/maps/" + name + ".yaml";
  (void)load_map(path.c_str(), options, *f->map, *f->grid);
  // The goal: of 32 seeded free cells, the one from which the most cells can be reached, so
  // that the whole-map policy covers the map's main free space.
  socnav::hal::Random rng(7);
  std::uint32_t most = 0;
  for (int tries = 0, found = 0; tries < 100000 && found < 32; ++tries) {
    const GridCell c = f->grid->cell_of(rng.below(f->grid->cell_count()));
    if (!f->grid->free(c)) continue;
    ++found;
    (void)planner().solve(*f->grid, c, MdpOptions{});
    if (planner().stats().reachable_cells > most) {
      most = planner().stats().reachable_cells;
      f->goal = c;
    }
  }
  cache.emplace_back(key, std::move(f));
  return *cache.back().second;
}

// Baseline: a textbook Dijkstra with std::priority_queue and lazy deletion, over the same moves
// and costs.
void plain_dijkstra(const PlanningGrid& grid, GridCell goal, std::vector<double>& dist) {
  dist.assign(grid.cell_count(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[grid.index(goal)] = 0.0;
  queue.push({0.0, grid.index(goal)});
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > dist[k]) continue;
    const GridCell c = grid.cell_of(k);
    for (std::size_t m = 0; m < kMoveCount; ++m) {
      const GridCell n{c.i - kMoves[m].di, c.j - kMoves[m].dj};
      if (!grid.contains(n) || !grid.move_allowed(n, m)) continue;
      const double nd = d + grid.move_cost(n, m);
      if (nd < dist[grid.index(n)]) {
        dist[grid.index(n)] = nd;
        queue.push({nd, grid.index(n)});
      }
    }
  }
}

void run_dijkstra(benchmark::State& state, Fixture& f) {
  std::vector<double> dist;
  for (auto _ : state) {
    plain_dijkstra(*f.grid, f.goal, dist);
    benchmark::DoNotOptimize(dist.data());
  }
  state.counters["cells"] = f.grid->cell_count();
}

void run_mdp(benchmark::State& state, Fixture& f, double slip) {
  MdpOptions options;
  options.slip_probability = slip;
  for (auto _ : state) benchmark::DoNotOptimize(planner().solve(*f.grid, f.goal, options).ok());
  state.counters["cells"] = f.grid->cell_count();
  state.counters["reachable"] = planner().stats().reachable_cells;
  state.counters["sweeps"] = planner().stats().sweeps;
}

void BM_Dijkstra_Synthetic(benchmark::State& s) {
  run_dijkstra(s, synthetic(s.range(0)));
}
void BM_Mdp_Synthetic(benchmark::State& s) {
  run_mdp(s, synthetic(s.range(0)), 0.0);
}
void BM_MdpSlip10_Synthetic(benchmark::State& s) {
  run_mdp(s, synthetic(s.range(0)), 0.1);
}
BENCHMARK(BM_Dijkstra_Synthetic)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mdp_Synthetic)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MdpSlip10_Synthetic)->Arg(256)->Unit(benchmark::kMillisecond);

const char* const kMapNames[] = {"tb3_sandbox", "depot", "willow-2010-02-18-0.10",
                                 "map_office_raw"};
// Arg 0: map, arg 1: planning resolution in centimetres.
void BM_Dijkstra_SharedMap(benchmark::State& s) {
  run_dijkstra(s, shared_map(kMapNames[s.range(0)], s.range(1) / 100.0));
  s.SetLabel(kMapNames[s.range(0)]);
}
void BM_Mdp_SharedMap(benchmark::State& s) {
  run_mdp(s, shared_map(kMapNames[s.range(0)], s.range(1) / 100.0), 0.0);
  s.SetLabel(kMapNames[s.range(0)]);
}
// 50 cm: the global grid's default (planner.global_resolution_m); 75 cm: the paper's.
BENCHMARK(BM_Dijkstra_SharedMap)
    ->ArgsProduct({{0, 1, 2, 3}, {75, 50, 10}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mdp_SharedMap)
    ->ArgsProduct({{0, 1, 2, 3}, {75, 50, 10}})
    ->Unit(benchmark::kMicrosecond);

// The Avoid replan on the paper's 10 x 10 local window: a person two cells ahead on a straight
// 40-cell corridor path.
void BM_LocalReplan10x10(benchmark::State& state) {
  static auto grid = std::make_unique<PlanningGrid>();
  static auto replanner = std::make_unique<LocalReplanner>();
  static GridPath path, out;
  std::vector<std::uint8_t> cells(48 * 16, 0);
  (void)grid->assign(48, 16, 0.75, 0.0, 0.0, cells);
  path.clear();
  for (int i = 2; i < 44; ++i) (void)path.try_push_back({i, 8});
  (void)grid->mark_person(6.5 * 0.75, 8.5 * 0.75, 0.4);
  for (auto _ : state) benchmark::DoNotOptimize(replanner->replan(*grid, path, 2, 10, out).ok());
  state.counters["expanded"] = replanner->stats().expanded_cells;
}
BENCHMARK(BM_LocalReplan10x10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
