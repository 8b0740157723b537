// despot_bench: the DESPOT solver on the benchmark POMDPs of the literature, run as the control
// loop would run it: every step (sampling the scenarios, the search, the belief update and the
// tree reset) must fit the budget. Prints the mean discounted return with its standard error and
// the step times, and writes the same with --json.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "socnav/firmware/json_writer.hpp"
#include "socnav/firmware/stage_stats.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/realtime.hpp"
#include "socnav/planner/despot/despot_solver.hpp"
#include "socnav/planner/despot/laser_tag.hpp"
#include "socnav/planner/despot/particle_belief.hpp"
#include "socnav/planner/despot/rock_sample.hpp"
#include "socnav/planner/despot/tag.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace hal = socnav::hal;
namespace dp = socnav::planner::despot;
namespace fw = socnav::firmware;

constexpr CliOption kOptions[] = {
    {"model", "NAME", "tag, lasertag, rs78, rs1111 or rs1515"},
    {"episodes", "N", "episodes to run (default 100)"},
    {"budget-ms", "B", "time per step, search and belief update included (default 100)"},
    {"trials", "N", "a fixed number of trials per step instead of a time budget"},
    {"seed", "S", "seed of the first episode (default 1)"},
    {"realtime-priority", "N",
     "run under SCHED_FIFO at N (1-99), memory locked, as the loop can (default 0: not)"},
    {"scenarios", "K", "sampled scenarios (default 500)"},
    {"depth", "D", "search depth (default 90)"},
    {"max-nodes", "N",
     "belief-node pool (default 200000, RS(15,15) 800000; action nodes the same)"},
    {"max-tree-particles", "N", "particle pool of the tree (default 2000000)"},
    {"belief-particles", "N", "particles of the belief (default 5000)"},
    {"max-steps", "N", "steps per episode at most (default 90)"},
    {"lambda", "L",
     "regularisation constant: the cost of a policy node (default the model's: 0.01 for Tag and "
     "LaserTag, 0 for RockSample)"},
    {"rollouts", "KIND", "split (by observation, the papers' default policy; default) or blind"},
    {"json", "FILE", "write the figures to FILE"},
};

struct Options {
  std::uint64_t episodes = 100;
  std::uint64_t budget_ms = 100;
  std::uint64_t trials = 0;
  std::uint64_t seed = 1;
  std::uint64_t scenarios = 500;
  std::uint64_t depth = 90;
  std::uint64_t max_nodes = 0;           // 0: the model's default
  std::uint64_t max_tree_particles = 0;  // 0: the model's default
  std::uint64_t belief_particles = 5000;
  std::uint64_t max_steps = 90;
  double lambda = -1.0;  // negative: the model's default
  bool split_rollouts = true;
};

struct Figures {
  std::vector<double> returns;
  fw::StageStats step_us;  // whole steps
  fw::StageStats search_us;
  fw::StageStats update_us;  // belief update and scenario sampling
  std::uint64_t steps = 0;
  std::uint64_t steps_over_budget = 0;  // more than 5 % over
  // Of those, the steps whose own CPU time was also more than 5 % over: the rest ran within the
  // budget and were held off the CPU by other work on the machine.
  std::uint64_t steps_over_budget_on_cpu = 0;
  std::uint64_t trials = 0;
  std::uint32_t peak_vnodes = 0;
  std::uint32_t peak_tree_particles = 0;
  std::uint64_t pool_exhaustions = 0;
  std::uint64_t depletions = 0;
  std::uint64_t heap_allocations = 0;
  std::size_t pool_bytes = 0;
  double model_steps_per_s = 0.0;
  double trials_per_s = 0.0;
  // The slowest step, taken apart: where its time went, and how much of it the thread ran (less
  // than the wall time: the thread was made to wait, by the machine, not by the step's work).
  struct SlowestStep {
    double wall_ms = 0.0, cpu_ms = 0.0;
    double search_ms = 0.0, search_past_deadline_ms = 0.0;
    double update_ms = 0.0,
           update_allowance_ms = 0.0;  // sampling + belief update, and the room left for it
    std::uint64_t episode = 0, step = 0, trials = 0;
  } slowest;
};

// The model's raw simulation speed, the baseline trials per second are compared with.
template <typename M>
double model_steps_per_second(const M& model, hal::Clock& clock) {
  dp::StepRandom rng(99);
  typename M::State s = model.sample_initial(rng);
  std::uint64_t steps = 0;
  const hal::TimeNs start = clock.now_ns();
  hal::TimeNs now = start;
  while (now - start < 200 * hal::kNsPerMs) {
    for (int i = 0; i < 10'000; ++i) {
      double reward = 0.0;
      dp::Observation obs = 0;
      if (model.step(s, rng, static_cast<int>(rng.below(model.num_actions())), reward, obs)) {
        s = model.sample_initial(rng);
      }
    }
    steps += 10'000;
    now = clock.now_ns();
  }
  return static_cast<double>(steps) / hal::ns_to_s(now - start);
}

template <typename M>
int run(const M& model, const Options& o, Figures& f) {
  hal::MonotonicClock clock;
  auto solver = std::make_unique<dp::Solver<M>>();
  dp::SolverConfig config;
  config.scenarios = static_cast<std::uint32_t>(o.scenarios);
  config.lambda = o.lambda;
  config.split_rollouts = o.split_rollouts;
  config.search_depth = static_cast<std::uint32_t>(o.depth);
  config.max_vnodes = config.max_qnodes = static_cast<std::uint32_t>(o.max_nodes);
  config.max_tree_particles = static_cast<std::uint32_t>(o.max_tree_particles);
  if (auto s = solver->init(model, config); !s) {
    std::fprintf(stderr, "despot_bench: %s\n", s.error().message.c_str());
    return 2;
  }
  auto belief = std::make_unique<dp::ParticleBelief<M>>();
  if (auto s = belief->init(model, static_cast<std::uint32_t>(o.belief_particles)); !s) {
    std::fprintf(stderr, "despot_bench: %s\n", s.error().message.c_str());
    return 2;
  }
  std::vector<typename M::State> starts(o.scenarios);
  std::vector<typename M::State> initial(o.belief_particles);
  f.pool_bytes = solver->pool_bytes() + belief->pool_bytes();
  f.model_steps_per_s = model_steps_per_second(model, clock);

  const hal::TimeNs budget_ns = static_cast<hal::TimeNs>(o.budget_ms) * hal::kNsPerMs;
  hal::TimeNs update_estimate_ns = budget_ns / 10;  // until measured
  hal::TimeNs search_total_ns = 0;
  const hal::alloc::Scope allocations;  // everything after initialisation
  for (std::uint64_t e = 0; e < o.episodes; ++e) {
    hal::Random world(o.seed + e);
    hal::Random planner_rng((o.seed + e) * 7919 + 1);
    dp::StepRandom start_rng(world.next_u64());
    typename M::State truth = model.sample_initial(start_rng);
    for (auto& s : initial) {
      dp::StepRandom r(planner_rng.next_u64());
      s = model.initial_belief_particle(truth, r);
    }
    belief->assign(initial);
    double discounted = 0.0, discount = 1.0;
    for (std::uint64_t t = 0; t < o.max_steps; ++t) {
      const hal::TimeNs t0 = clock.now_ns();
      const hal::TimeNs cpu0 = hal::thread_cpu_time_ns();
      const hal::TimeNs allowance_ns = update_estimate_ns;
      belief->sample(starts, planner_rng);
      dp::SearchLimits limits;
      if (o.trials > 0) {
        limits.max_trials = static_cast<std::uint32_t>(o.trials);
      } else {
        limits.clock = &clock;
        limits.deadline_ns = t0 + budget_ns - update_estimate_ns;
      }
      dp::SearchStats stats;
      const hal::TimeNs s0 = clock.now_ns();
      const dp::ValuedAction action = solver->search(starts, planner_rng.next_u64(), limits, stats);
      const hal::TimeNs s1 = clock.now_ns();
      dp::StepRandom world_step(world.next_u64());
      double reward = 0.0;
      dp::Observation obs = 0;
      const bool terminal = model.step(truth, world_step, action.action, reward, obs);
      discounted += discount * reward;
      discount *= model.discount();
      if (!terminal) {
        if (!belief->update(action.action, obs, planner_rng)) ++f.depletions;
      }
      const hal::TimeNs t1 = clock.now_ns();
      // The next search leaves room for the slowest update and sampling seen, with a margin.
      const hal::TimeNs cpu1 = hal::thread_cpu_time_ns();
      const hal::TimeNs update_ns = (t1 - s1) + (s0 - t0);
      update_estimate_ns = std::max<hal::TimeNs>(update_estimate_ns * 9 / 10, update_ns * 3 / 2);
      const hal::TimeNs step_ns = t1 - t0;
      if (hal::ns_to_ms(step_ns) > f.slowest.wall_ms) {
        f.slowest = {hal::ns_to_ms(step_ns),
                     hal::ns_to_ms(cpu1 - cpu0),
                     hal::ns_to_ms(s1 - s0),
                     o.trials > 0 ? 0.0 : hal::ns_to_ms(s1 - limits.deadline_ns),
                     hal::ns_to_ms(update_ns),
                     hal::ns_to_ms(allowance_ns),
                     e,
                     t,
                     stats.trials};
      }
      f.step_us.record(static_cast<std::uint64_t>(step_ns / 1000), 0, step_ns > budget_ns, 0);
      f.search_us.record(static_cast<std::uint64_t>((s1 - s0) / 1000), 0, false, 0);
      f.update_us.record(static_cast<std::uint64_t>(update_ns / 1000), 0, false, 0);
      if (o.trials == 0 && step_ns > budget_ns + budget_ns / 20) {
        ++f.steps_over_budget;
        if (cpu1 - cpu0 > budget_ns + budget_ns / 20) ++f.steps_over_budget_on_cpu;
      }
      ++f.steps;
      f.trials += stats.trials;
      search_total_ns += s1 - s0;
      f.peak_vnodes = std::max(f.peak_vnodes, stats.vnodes);
      f.peak_tree_particles = std::max(f.peak_tree_particles, stats.tree_particles);
      if (stats.pool_exhausted) ++f.pool_exhaustions;
      if (terminal) break;
    }
    f.returns.push_back(discounted);
  }
  f.heap_allocations = allocations.allocations();
  f.trials_per_s =
      search_total_ns > 0 ? static_cast<double>(f.trials) / hal::ns_to_s(search_total_ns) : 0.0;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("despot_bench", "DESPOT on Tag, LaserTag and RockSample with a per-step time budget.",
          kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  Options o;
  if (!cli.number("episodes", 100, 1, 100'000, o.episodes) ||
      !cli.number("budget-ms", 100, 1, 60'000, o.budget_ms) ||
      !cli.number("trials", 0, 0, 10'000'000, o.trials) ||
      !cli.number("seed", 1, 0, UINT32_MAX, o.seed) ||
      !cli.number("scenarios", 500, 1, 100'000, o.scenarios) ||
      !cli.number("depth", 90, 1, 1'000, o.depth) ||
      !cli.number("max-nodes", 0, 16, 100'000'000, o.max_nodes) ||
      !cli.number("max-tree-particles", 0, 16, 1'000'000'000, o.max_tree_particles) ||
      !cli.number("belief-particles", 5000, 1, 10'000'000, o.belief_particles) ||
      !cli.number("max-steps", 90, 1, 100'000, o.max_steps)) {
    return 2;
  }
  std::uint64_t realtime_priority = 0;
  if (!cli.real("lambda", o.lambda, 0.0, 1e6, o.lambda) ||
      !cli.number("realtime-priority", 0, 0, hal::kMaxRealtimePriority, realtime_priority)) {
    return 2;
  }
  const std::string_view rollouts = cli.text("rollouts", "split");
  if (rollouts != "split" && rollouts != "blind") {
    std::fprintf(stderr, "despot_bench: --rollouts must be split or blind, not %.*s\n",
                 static_cast<int>(rollouts.size()), rollouts.data());
    return 2;
  }
  o.split_rollouts = rollouts == "split";
  const std::string_view name = cli.text("model", "tag");
  // The DESPOT authors' released settings: a pruning constant of 0.01 for Tag and LaserTag, none
  // for RockSample.
  if (o.lambda < 0.0) o.lambda = name == "tag" || name == "lasertag" ? 0.01 : 0.0;
  // RS(15,15) has 20 actions, 15 of them checks that split a node in two: an expansion adds 35
  // belief nodes, and at 0.1 s a step the search outgrows the node pools the other models fill
  // in a whole budget. Four times those (fixed) let it use its budget.
  const bool large_tree = name == "rs1515";
  if (o.max_nodes == 0) o.max_nodes = large_tree ? 800'000 : 200'000;
  if (o.max_tree_particles == 0) o.max_tree_particles = 2'000'000;
  if (realtime_priority > 0) {
    if (auto status = hal::enter_realtime(static_cast<int>(realtime_priority)); !status) {
      std::fprintf(stderr, "despot_bench: %s\n", status.error().message.c_str());
      return 2;
    }
    // Step after step with no pause between: past the kernel's real-time share the steps stall.
    if (const double share = hal::realtime_runtime_share(); share > 0.0 && share < 1.0) {
      std::fprintf(
          stderr,
          "despot_bench: note: real-time threads may run %.1f %% of each second "
          "(kernel.sched_rt_runtime_us); this benchmark runs without a pause and will be held "
          "off the CPU for the rest\n",
          100.0 * share);
    }
  }
  // The episodes' vectors are reserved here, before the counted part.
  Figures f;
  f.returns.reserve(o.episodes);
  int rc = 0;
  if (name == "tag") {
    static const dp::Tag tag;
    rc = run(tag, o, f);
  } else if (name == "lasertag") {
    static const dp::LaserTag laser_tag;
    rc = run(laser_tag, o, f);
  } else if (name == "rs78" || name == "rs1111" || name == "rs1515") {
    const int n = name == "rs78" ? 7 : name == "rs1111" ? 11 : 15;
    auto model = dp::RockSample::make(n, n == 7 ? 8 : n);
    if (!model) {
      std::fprintf(stderr, "despot_bench: %s\n", model.error().message.c_str());
      return 2;
    }
    rc = run(model.value(), o, f);
  } else {
    std::fprintf(stderr,
                 "despot_bench: unknown model '%.*s' (tag, lasertag, rs78, rs1111, rs1515)\n",
                 static_cast<int>(name.size()), name.data());
    return 2;
  }
  if (rc != 0) return rc;

  const double n = static_cast<double>(f.returns.size());
  double mean = 0.0;
  for (double r : f.returns) mean += r / n;
  double var = 0.0;
  for (double r : f.returns) var += (r - mean) * (r - mean) / std::max(1.0, n - 1);
  const double stderr_ = std::sqrt(var / n);
  const double ms = 1e-3;
  std::printf("despot_bench %.*s: %llu episodes, K %llu, lambda %g, %s\n",
              static_cast<int>(name.size()), name.data(),
              static_cast<unsigned long long>(o.episodes),
              static_cast<unsigned long long>(o.scenarios), o.lambda,
              o.trials ? "fixed trials" : "time budget");
  std::printf("mean discounted return %.2f +/- %.2f (standard error)\n", mean, stderr_);
  std::printf(
      "step ms: mean %.2f p99 %.2f max %.2f (budget %llu; %llu of %llu steps over by >5%%, "
      "%llu of them also on the CPU)\n",
      f.step_us.mean_us() * ms, f.step_us.p99_us() * ms, f.step_us.max_us() * ms,
      static_cast<unsigned long long>(o.budget_ms),
      static_cast<unsigned long long>(f.steps_over_budget),
      static_cast<unsigned long long>(f.steps),
      static_cast<unsigned long long>(f.steps_over_budget_on_cpu));
  std::printf("search ms mean %.2f, belief update + sampling ms mean %.2f max %.2f\n",
              f.search_us.mean_us() * ms, f.update_us.mean_us() * ms, f.update_us.max_us() * ms);
  const auto& w = f.slowest;
  std::printf(
      "slowest step (episode %llu, step %llu): %.2f ms wall, %.2f ms on the CPU; search %.2f ms "
      "(%+.2f ms past its deadline, %llu trials), sampling + update %.2f ms (%.2f ms left for "
      "it)\n",
      static_cast<unsigned long long>(w.episode), static_cast<unsigned long long>(w.step),
      w.wall_ms, w.cpu_ms, w.search_ms, w.search_past_deadline_ms,
      static_cast<unsigned long long>(w.trials), w.update_ms, w.update_allowance_ms);
  std::printf("trials/step %.1f, trials/s %.0f, model steps/s %.0f (ratio %.2e)\n",
              f.steps ? static_cast<double>(f.trials) / f.steps : 0.0, f.trials_per_s,
              f.model_steps_per_s, f.trials_per_s / f.model_steps_per_s);
  std::printf(
      "peak nodes %u, peak tree particles %u, pool exhaustions %llu, depletions %llu, "
      "pools %.1f MB, heap allocations after init %llu\n",
      f.peak_vnodes, f.peak_tree_particles, static_cast<unsigned long long>(f.pool_exhaustions),
      static_cast<unsigned long long>(f.depletions), f.pool_bytes / 1e6,
      static_cast<unsigned long long>(f.heap_allocations));

  if (const char* path = cli.text("json", nullptr)) {
    std::FILE* out = std::fopen(path, "w");
    if (out == nullptr) {
      std::fprintf(stderr, "despot_bench: %s: cannot write\n", path);
      return 1;
    }
    fw::JsonWriter json(out);
    json.begin_object();
    json.value("model", name);
    json.value("episodes", o.episodes);
    json.value("budget_ms", o.budget_ms);
    json.value("fixed_trials", o.trials);
    json.value("scenarios", o.scenarios);
    json.value("seed", o.seed);
    json.value("lambda", o.lambda);
    json.value("mean_discounted_return", mean);
    json.value("stderr", stderr_);
    json.value("mean_step_ms", f.step_us.mean_us() * ms);
    json.value("p99_step_ms", static_cast<double>(f.step_us.p99_us()) * ms);
    json.value("max_step_ms", static_cast<double>(f.step_us.max_us()) * ms);
    json.value("steps", f.steps);
    json.value("steps_over_budget", f.steps_over_budget);
    json.value("steps_over_budget_on_cpu", f.steps_over_budget_on_cpu);
    json.begin_object("slowest_step");
    json.value("episode", f.slowest.episode);
    json.value("step", f.slowest.step);
    json.value("wall_ms", f.slowest.wall_ms);
    json.value("cpu_ms", f.slowest.cpu_ms);
    json.value("search_ms", f.slowest.search_ms);
    json.value("search_past_deadline_ms", f.slowest.search_past_deadline_ms);
    json.value("update_ms", f.slowest.update_ms);
    json.value("update_allowance_ms", f.slowest.update_allowance_ms);
    json.value("trials", f.slowest.trials);
    json.end_object();
    json.value("trials_per_step", f.steps ? static_cast<double>(f.trials) / f.steps : 0.0);
    json.value("trials_per_s", f.trials_per_s);
    json.value("model_steps_per_s", f.model_steps_per_s);
    json.value("peak_vnodes", std::uint64_t{f.peak_vnodes});
    json.value("peak_tree_particles", std::uint64_t{f.peak_tree_particles});
    json.value("pool_exhaustions", f.pool_exhaustions);
    json.value("belief_depletions", f.depletions);
    json.value("max_nodes", o.max_nodes);
    json.value("max_tree_particles", o.max_tree_particles);
    json.value("pool_bytes", std::uint64_t{f.pool_bytes});
    json.value("heap_allocations_after_init", f.heap_allocations);
    // Episode by episode, in seed order: two settings run on the same seeds meet the same worlds,
    // so their paired differences are far less noisy than the two means.
    json.begin_array("episode_returns");
    for (const double r : f.returns) json.value({}, r);
    json.end_array();
    json.end_object();
    json.finish();
    std::fclose(out);
  }
  return 0;
}
