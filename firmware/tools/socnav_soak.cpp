// socnav_soak: a long run of the firmware in one process, on virtual time: runs of the paper
// scenario and of a real map with people (depot_social), back to back, until the cycles asked for
// (a million by default). It checks what a robot running for days needs: no deadline missed, no
// heap in any cycle, the lists that live from cycle to cycle empty at each run's start and their
// run peaks not climbing from run to run, the search's pools (emptied each search) well within
// their capacity, and a resident set that stays flat. It also prints how fast each 32-bit counter
// of the loop runs and when it would wrap. It exits 1 when a check fails. A program, not a CI test:
// a million cycles take most of an hour.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "cli.hpp"
#include "socnav/firmware/config_file.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/sim/scenario_file.hpp"
#include "socnav/sim/sim_session.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;

constexpr CliOption kOptions[] = {
    {"cycles", "N", "cycles in all (default 1000000)"},
    {"config", "FILE", "configuration (default: the defaults with planner.social.max_trials 50)"},
    {"seed", "S", "first run's seed (default 1)"},
    {"warm-up", "N", "runs before the lasting lists' peaks are compared (default 20)"},
};

// What the pools and lists of the loop hold at most, over a stretch of cycles.
struct Marks {
  std::uint32_t vnodes = 0, qnodes = 0, tree_particles = 0;  // DESPOT's pools in a search
  std::uint32_t tracks = 0;                                  // the tracker's
  std::uint32_t belief_people = 0;                           // the belief's person slots
  std::size_t recorder_frame_bytes = 0;                      // the flight recorder's frames

  void take(const fw::Firmware& f) {
    const socnav::planner::SocialDecision& d = f.plan_stage().last_decision();
    vnodes = std::max(vnodes, d.tree_vnodes);
    qnodes = std::max(qnodes, d.tree_qnodes);
    tree_particles = std::max(tree_particles, d.tree_particles);
    tracks = std::max(tracks, static_cast<std::uint32_t>(f.people().tracker().tracks().size()));
    belief_people = std::max(belief_people, d.people);
    recorder_frame_bytes = std::max(recorder_frame_bytes, f.recorder().largest_frame_bytes());
  }
  void print(const char* label) const {
    std::printf(
        "  %-10s vnodes %6u  qnodes %6u  tree particles %7u  tracks %2u  belief people %u  "
        "recorder frame %zu B\n",
        label, vnodes, qnodes, tree_particles, tracks, belief_people, recorder_frame_bytes);
  }
};

// One lasting list's peak in each run after the warm-up. The firmware empties these lists at each
// run's start, so a leak shows as peaks that climb from run to run. The mark over all runs climbs
// too, but only as rarer crowds come by (a seventh track for a denser crowd), which is load: the
// later half's mean peak is compared with the earlier half's instead.
struct PeakTrend {
  const char* name;
  std::vector<double> peaks;

  struct Halves {
    double earlier = 0, later = 0, standard_error = 0;
  };
  Halves halves() const {
    const std::size_t half = peaks.size() / 2;
    const auto mean_var = [this](std::size_t from, std::size_t to, double& var) {
      double sum = 0, sum2 = 0;
      for (std::size_t k = from; k < to; ++k) sum += peaks[k], sum2 += peaks[k] * peaks[k];
      const double n = static_cast<double>(to - from), mean = sum / n;
      var = n > 1 ? std::max(0.0, (sum2 - n * mean * mean) / (n - 1)) : 0.0;
      return mean;
    };
    Halves h;
    double var_a = 0, var_b = 0;
    h.earlier = mean_var(0, half, var_a);
    h.later = mean_var(half, peaks.size(), var_b);
    h.standard_error = std::sqrt(var_a / static_cast<double>(half) +
                                 var_b / static_cast<double>(peaks.size() - half));
    return h;
  }
  // Too few runs to tell (under 10 after the warm-up) counts as not climbing.
  bool judged() const { return peaks.size() >= 10; }
  // Climbing: the later half's mean above the earlier half's by more than three standard errors
  // of the difference (and by anything at all when every run peaked alike).
  bool climbs() const {
    if (!judged()) return false;
    const Halves h = halves();
    return h.later > h.earlier + std::max(3.0 * h.standard_error, 1e-9);
  }
  void print() const {
    if (!judged()) {
      std::printf("  %-16s %zu runs after the warm-up: too few to compare\n", name, peaks.size());
      return;
    }
    const Halves h = halves();
    std::printf(
        "  %-16s mean run peak %.2f in the earlier half, %.2f in the later (+/- %.2f): %s\n", name,
        h.earlier, h.later, h.standard_error, climbs() ? "CLIMBS" : "level");
  }
};

long resident_kb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return -1;
  long pages = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &pages, &resident);
  std::fclose(f);
  return n == 2 ? resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

// A counter of 32 bits the loop keeps, its fastest rate in a run (from its value after the run's
// first cycle to its last), and when it would wrap at that rate.
struct Counter32 {
  const char* name;
  std::uint64_t most_per_cycle_x1e6 = 0;  // per million cycles
  void take(std::uint32_t first, std::uint32_t last, std::uint64_t cycles) {
    if (cycles < 2) return;
    const std::uint32_t steps = last - first;
    most_per_cycle_x1e6 =
        std::max(most_per_cycle_x1e6, std::uint64_t{steps} * 1'000'000 / (cycles - 1));
  }
  double years_to_wrap(double cycle_s) const {
    if (most_per_cycle_x1e6 == 0) return 1e9;
    const double cycles = 4294967296.0 * 1e6 / static_cast<double>(most_per_cycle_x1e6);
    return cycles * cycle_s / (365.25 * 86400.0);
  }
};

fw::SimSession g_session;

}  // namespace

int main(int argc, char** argv) {
  Cli cli("socnav_soak", "A million cycles of the firmware on the simulated world.", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  std::uint64_t cycles_wanted = 0, seed = 0, warm_up = 0;
  if (!cli.number("cycles", 1'000'000, 1, 1'000'000'000, cycles_wanted) ||
      !cli.number("seed", 1, 0, UINT32_MAX, seed) ||
      !cli.number("warm-up", 20, 1, 100'000, warm_up)) {
    return 2;
  }
  fw::Config config;
  config.planner.social_max_trials = 50;  // a million cycles in well under an hour
  if (const char* path = cli.text("config", nullptr)) {
    auto loaded = fw::load_config_file(path);
    if (!loaded) {
      std::fprintf(stderr, "socnav_soak: %s\n", loaded.error().message.c_str());
      return 2;
    }
    config = loaded.value();
  }
  config.sim.render_camera = false;
  auto paper = fw::find_scenario("paper");
  auto depot = fw::find_scenario("depot_social");
  if (!paper || !depot) {
    std::fprintf(stderr, "socnav_soak: %s\n", (!paper ? paper : depot).error().message.c_str());
    return 2;
  }
  if (auto s = g_session.init(config); !s) {
    std::fprintf(stderr, "socnav_soak: %s\n", s.error().message.c_str());
    return 2;
  }
  const double cycle_s = config.loop.period_us * 1e-6;
  std::printf("socnav_soak: %" PRIu64 " cycles of paper and depot_social, runs from seed %" PRIu64
              ", planner.social.max_trials %u\n",
              cycles_wanted, seed, config.planner.social_max_trials);
  Marks warm, after;
  PeakTrend trends[] = {{"tracks", {}}, {"belief people", {}}, {"recorder frame B", {}}};
  std::uint64_t runs_not_emptied = 0;  // a lasting list not empty at a run's start
  Counter32 counters[] = {{"scan sequence"}, {"odometry sequence"}, {"track id"}, {"path version"}};
  std::uint64_t cycles = 0, runs = 0, misses = 0, cpu_misses = 0, heap = 0, reached = 0,
                contacts = 0;
  long rss_start_kb = -1, rss_max_kb = 0, rss_end_kb = 0;
  std::uint64_t report_at = 100'000;
  while (cycles < cycles_wanted) {
    const bool on_depot = runs % 2 == 1;
    const hal::sim::ScenarioTemplate& t = on_depot ? depot.value() : paper.value();
    if (on_depot) {
      if (auto loaded = g_session.load_map_file(t.map_file.c_str()); !loaded) {
        std::fprintf(stderr, "socnav_soak: %s\n", loaded.error().message.c_str());
        return 2;
      }
    }
    auto scenario = g_session.scenario(t, seed + runs);
    if (!scenario) {
      std::fprintf(stderr, "socnav_soak: %s\n", scenario.error().message.c_str());
      return 2;
    }
    if (auto begun = g_session.begin_run(scenario.value(), seed + runs); !begun) {
      std::fprintf(stderr, "socnav_soak: run %" PRIu64 ": %s\n", runs,
                   begun.error().message.c_str());
      return 2;
    }
    const fw::Firmware& f = g_session.firmware();
    if (!f.people().tracker().tracks().empty()) ++runs_not_emptied;
    const std::uint64_t misses_before = f.executive().loop_stats().deadline_misses;
    const std::uint64_t cpu_misses_before = f.executive().loop_stats().deadline_misses_on_cpu;
    Marks& marks = runs < warm_up ? warm : after;
    Marks run_marks;
    fw::SimRunResult result;
    g_session.start_result(result);
    const std::uint64_t limit = static_cast<std::uint64_t>(scenario.value().time_limit_ns /
                                                           hal::us_to_ns(config.loop.period_us));
    std::uint64_t run_cycles = 0;
    std::array<std::uint32_t, 4> first{};
    const auto counter_values = [&f] {
      return std::array<std::uint32_t, 4>{
          f.snapshot().scan.sequence, f.snapshot().odometry_raw.sequence,
          f.people().tracker().next_id(), f.navigation().path_version()};
    };
    {
      const hal::alloc::Scope in_cycles;
      while (run_cycles < limit && cycles + run_cycles < cycles_wanted &&
             !g_session.world().stats().reached_goal) {
        g_session.run_cycle(result);
        marks.take(f);
        run_marks.take(f);
        if (run_cycles == 0) first = counter_values();
        ++run_cycles;
      }
      heap += in_cycles.allocations();
    }
    g_session.finish_result(result);
    if (runs >= warm_up) {
      trends[0].peaks.push_back(run_marks.tracks);
      trends[1].peaks.push_back(run_marks.belief_people);
      trends[2].peaks.push_back(static_cast<double>(run_marks.recorder_frame_bytes));
    }
    const std::array<std::uint32_t, 4> last = counter_values();
    for (std::size_t k = 0; k < last.size(); ++k) counters[k].take(first[k], last[k], run_cycles);
    misses += f.executive().loop_stats().deadline_misses - misses_before;
    cpu_misses += f.executive().loop_stats().deadline_misses_on_cpu - cpu_misses_before;
    reached += result.metrics.reached_goal ? 1 : 0;
    contacts += result.metrics.collisions_robot;
    cycles += run_cycles;
    ++runs;
    const long rss = resident_kb();
    if (runs == 1 || runs == warm_up) rss_start_kb = rss;  // the warm-up's end, or the first
    rss_max_kb = std::max(rss_max_kb, rss);
    rss_end_kb = rss;
    if (cycles >= report_at || cycles >= cycles_wanted) {
      std::printf("%9" PRIu64 " cycles, %5" PRIu64 " runs: misses %" PRIu64 " (%" PRIu64
                  " on the loop's own CPU time), heap %" PRIu64 ", reached %" PRIu64
                  ", robot-driven contacts %" PRIu64 ", RSS %ld kB\n",
                  cycles, runs, misses, cpu_misses, heap, reached, contacts, rss);
      std::fflush(stdout);
      report_at += 100'000;
    }
  }
  std::printf("pools' high-water marks (the first %" PRIu64 " runs, then the rest):\n", warm_up);
  warm.print("first");
  after.print("after");
  std::printf(
      "  capacities: vnodes and qnodes %u each, tree particles %u, tracks %zu, belief "
      "people %d, recorder frame %zu B\n",
      g_session.firmware().social_planner().config().max_vnodes,
      g_session.firmware().social_planner().config().max_tree_particles,
      socnav::perception::PersonTracker::kMaxTracks, socnav::planner::PeopleBelief::kMaxPeople,
      fw::FlightRecorder::kMaxFrameBytes);
  std::printf("lasting lists: %" PRIu64 " runs began with tracks left over; each run's peak:\n",
              runs_not_emptied);
  for (const PeakTrend& t : trends) t.print();
  // The loop compares each of these for equality only (a new scan, odometry, track or path),
  // never for order: a wrap passes unnoticed.
  std::printf(
      "32-bit counters (the fastest a run took each; years to wrap at %.0f Hz; the loop "
      "compares them for equality only):\n",
      1.0 / cycle_s);
  double soonest_years = 1e9;
  for (const Counter32& c : counters) {
    std::printf("  %-18s %.3f a cycle  %.1f years\n", c.name,
                static_cast<double>(c.most_per_cycle_x1e6) * 1e-6, c.years_to_wrap(cycle_s));
    soonest_years = std::min(soonest_years, c.years_to_wrap(cycle_s));
  }
  const fw::StageStats& cycle = g_session.firmware().executive().loop_stats().cycle;
  std::printf("cycle: p50 %" PRIu64 " us, p99 %" PRIu64 " us, max %" PRIu64
              " us (wall), CPU mean "
              "%.0f us; deadline misses %" PRIu64 ", %" PRIu64 " of them over on CPU time too\n",
              cycle.p50_us(), cycle.p99_us(), cycle.max_us(), cycle.cpu_mean_us(), misses,
              cpu_misses);
  std::printf("RSS: %ld kB after the warm-up, %ld kB at the end, %ld kB at most\n", rss_start_kb,
              rss_end_kb, rss_max_kb);
  const bool lists_flat =
      runs_not_emptied == 0 && std::none_of(std::begin(trends), std::end(trends),
                                            [](const PeakTrend& t) { return t.climbs(); });
  const std::uint32_t vnodes_capacity = g_session.firmware().social_planner().config().max_vnodes;
  const std::uint32_t particles_capacity =
      g_session.firmware().social_planner().config().max_tree_particles;
  const Marks& most = after.vnodes > warm.vnodes ? after : warm;
  const bool pools_roomy =
      2 * std::max(most.vnodes, most.qnodes) <= vnodes_capacity &&
      2 * std::max(warm.tree_particles, after.tree_particles) <= particles_capacity;
  const bool rss_flat = rss_end_kb <= rss_start_kb + 1024;  // within a megabyte
  const bool ok = misses == 0 && heap == 0 && lists_flat && pools_roomy && rss_flat;
  std::printf(
      "socnav_soak: %s: %" PRIu64 " cycles, %" PRIu64 " runs, misses %" PRIu64 ", heap %" PRIu64
      ", lasting lists %s, search pools %s, RSS %s; the first 32-bit counter wraps in %.1f "
      "years\n",
      ok ? "passed" : "FAILED", cycles, runs, misses, heap, lists_flat ? "level" : "CLIMBING",
      pools_roomy ? "within half their capacity" : "past half their capacity",
      rss_flat ? "flat" : "GREW", soonest_years);
  return ok ? 0 : 1;
}
