// DESPOT's search on Tag and LaserTag with a fixed number of trials, the children of each node's
// first action rolled out afresh (reuse 0) or taken from the node's own rollout (reuse 1).
//   build/host-release/tests/bench/solver_bench
// The two trees are the same (a unit test checks it), so the time ratio is the saving.
// RockSample(15,15)'s default policy on 500 particles of equal weight (counted, 0) and with one
// of them split in two (weighed, 1): the same value (a unit test checks it), so again the ratio
// is the saving; and its whole search, 30 trials.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "socnav/planner/despot/despot_solver.hpp"
#include "socnav/planner/despot/laser_tag.hpp"
#include "socnav/planner/despot/rock_sample.hpp"
#include "socnav/planner/despot/tag.hpp"

namespace {

using namespace socnav::planner::despot;

template <typename M>
void search_with_reuse(benchmark::State& state, const M& model) {
  SolverConfig config;  // K = 500, depth 90: the benchmark figures' set-up
  config.reuse_rollouts = state.range(0) != 0;
  auto solver = std::make_unique<Solver<M>>();
  if (!solver->init(model, config)) {
    state.SkipWithError("init");
    return;
  }
  StepRandom truth_rng(7);
  const typename M::State truth = model.sample_initial(truth_rng);
  std::vector<typename M::State> starts(config.scenarios);
  for (std::uint32_t i = 0; i < config.scenarios; ++i) {
    StepRandom r(1000 + i);
    starts[i] = model.initial_belief_particle(truth, r);
  }
  SearchLimits limits;
  limits.max_trials = 30;
  SearchStats stats;
  std::uint64_t trials = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver->search(starts, 11, limits, stats));
    trials += stats.trials;
  }
  state.counters["trials/s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
  state.counters["reused"] = stats.reused_rollouts;
}

void BM_TagSearch(benchmark::State& state) {
  static const Tag tag;
  search_with_reuse(state, tag);
}
BENCHMARK(BM_TagSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_LaserTagSearch(benchmark::State& state) {
  static const LaserTag laser_tag;
  search_with_reuse(state, laser_tag);
}
BENCHMARK(BM_LaserTagSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

const RockSample& rock_sample_15() {
  static const RockSample model = RockSample::make(15, 15).value();
  return model;
}

void BM_RockSampleDefaultPolicy(benchmark::State& state) {
  const RockSample& rs = rock_sample_15();
  std::vector<Particle<RockSample::State>> particles;
  for (std::uint32_t i = 0; i < 500; ++i) {
    StepRandom r(1000 + i);
    particles.push_back({rs.sample_initial(r), 1.0 / 500, i});
  }
  if (state.range(0) != 0) {
    particles[0].weight /= 2;
    particles.push_back(particles[0]);
  }
  for (auto _ : state) benchmark::DoNotOptimize(rs.analytic_default(particles));
}
BENCHMARK(BM_RockSampleDefaultPolicy)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RockSampleSearch(benchmark::State& state) {
  search_with_reuse(state, rock_sample_15());
}
BENCHMARK(BM_RockSampleSearch)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
