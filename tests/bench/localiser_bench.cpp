// The localiser's cost per update on the Willow Garage office map (0.1 m pixels): 500, 2000 and
// 5000 particles, weighing the default 60 of a UST-20LX scan's 1081 beams, against all 1081 in
// the same run. Each iteration moves the odometry 10 cm so that every update is a full one
// (motion, weighing, KLD count, low-variance resampling); the particle count is held fixed by
// setting the minimum to the maximum. A global search's update, beside them: all 5000 particles
// over the office, a tenth of the scan's log-likelihood, the estimate's beams traced for walls
// they pass through.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "../unit/planner/localisation_world.hpp"
#include "socnav/planner/map_loader.hpp"
#include "socnav/planner/monte_carlo_localiser.hpp"
#include "socnav/planner/planning_grid.hpp"

namespace {

using namespace socnav::planner;

struct WillowFixture {
  std::unique_ptr<ObstacleMap> map = std::make_unique<ObstacleMap>();
  std::unique_ptr<PlanningGrid> grid = std::make_unique<PlanningGrid>();
  std::unique_ptr<socnav::hal::LidarScan> scan = std::make_unique<socnav::hal::LidarScan>();
  PlanarPose truth{24.25, 20.25, 0.3};  // a free spot in the office (a map_routes pair's start)
  bool ok = false;

  WillowFixture() {
    const std::string path =
        std::string(SOCNAV_SOURCE_DIR) + "/tests/data/maps/willow-2010-02-18-0.10.yaml";
    ok = static_cast<bool>(load_map(path.c_str(), MapLoadOptions{}, *map, *grid));
    socnav::hal::Random noise(5);
    testing::cast_scan(*map, truth, 0.01, noise, *scan);
  }
};

WillowFixture& willow() {
  static WillowFixture f;
  return f;
}

// The localiser, set up with `config` on the office; null (the benchmark skipped) when it cannot
// be. One localiser serves every benchmark: the likelihood field is large.
MonteCarloLocaliser* localiser_on_willow(benchmark::State& state, const LocaliserConfig& config) {
  static auto mcl = std::make_unique<MonteCarloLocaliser>();
  if (!willow().ok) {
    state.SkipWithError("the Willow map did not load");
    return nullptr;
  }
  if (!mcl->configure(config) || !mcl->set_map(*willow().map)) {
    state.SkipWithError("the localiser refused its set-up");
    return nullptr;
  }
  return mcl.get();
}

void BM_LocaliserUpdate(benchmark::State& state) {
  LocaliserConfig config;
  config.max_particles = config.min_particles = static_cast<std::uint32_t>(state.range(0));
  config.beams = static_cast<std::uint32_t>(state.range(1));
  MonteCarloLocaliser* mcl = localiser_on_willow(state, config);
  if (mcl == nullptr) return;
  const WillowFixture& f = willow();
  PlanarPose odometry{};
  mcl->set_pose(f.truth, 0.1, 0.05, odometry);
  socnav::hal::TimeNs now = 0;
  for (auto _ : state) {
    odometry.x_m += 0.1;  // far enough for an update each time; the scan stays the truth's
    now += 100'000'000;
    benchmark::DoNotOptimize(mcl->update(odometry, now, *f.scan, true, {0.0, 0.0, 0.0}));
  }
  state.counters["particles"] = mcl->particle_count();
}
BENCHMARK(BM_LocaliserUpdate)
    ->Args({500, 60})
    ->Args({2000, 60})
    ->Args({5000, 60})
    ->Args({2000, 1081})
    ->Unit(benchmark::kMicrosecond);

void BM_GlobalSearchUpdate(benchmark::State& state) {
  MonteCarloLocaliser* mcl = localiser_on_willow(state, LocaliserConfig{});
  if (mcl == nullptr) return;
  const WillowFixture& f = willow();
  PlanarPose odometry{};
  socnav::hal::TimeNs now = 0;
  for (auto _ : state) {
    // Each timed update is a search's first: all 5000 particles scattered (untimed).
    state.PauseTiming();
    mcl->spread(odometry, now);
    state.ResumeTiming();
    odometry.yaw_rad = wrap_angle(odometry.yaw_rad + 0.1);  // turning: an update each time
    now += 250'000'000;
    benchmark::DoNotOptimize(mcl->update(odometry, now, *f.scan, true, {0.0, 0.0, 0.0}));
  }
  state.counters["particles"] = mcl->particle_count();
}
BENCHMARK(BM_GlobalSearchUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
