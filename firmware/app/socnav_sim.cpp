// socnav_sim: the firmware on the simulated HAL. Runs a scenario for a number of seeded runs,
// prints a summary and the timing-budget report, and writes the JSON report and pictures.
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "batch_progress.hpp"
#include "camera_finders.hpp"
#include "cli.hpp"
#include "socnav/drivers/net/ipv4.hpp"
#include "socnav/drivers/udp/udp_command_link.hpp"
#include "socnav/firmware/base_report.hpp"
#include "socnav/firmware/config_file.hpp"
#include "socnav/firmware/config_schema.hpp"
#include "socnav/firmware/memory_report.hpp"
#include "socnav/firmware/pacer.hpp"
#include "socnav/firmware/realtime_start.hpp"
#include "socnav/firmware/recording_file.hpp"
#include "socnav/firmware/report_file.hpp"
#include "socnav/firmware/timing_report.hpp"
#include "socnav/hal/sim/scenario_template.hpp"
#include "socnav/sim/batch_svg.hpp"
#include "socnav/sim/figure_text.hpp"
#include "socnav/sim/navigation_summary.hpp"
#include "socnav/sim/planner_comparison.hpp"
#include "socnav/sim/run_svg.hpp"
#include "socnav/sim/scenario_file.hpp"
#include "socnav/sim/sim_session.hpp"
#include "socnav/sim/time_strip.hpp"
#include "socnav/sim/trace_file.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace sim = socnav::hal::sim;

constexpr std::size_t kMaxRuns = 1000;

constexpr CliOption kOptions[] = {
    {"scenario", "NAME|FILE.yaml",
     "scenario to run: a shipped one by name (paper, the default; paper_social; empty) or a "
     "scenario file"},
    {"map", "FILE.yaml",
     "run on a ROS map_server map instead, nobody about (with --start and --goal)"},
    {"start", "X,Y", "with --map: the robot's start in metres, in the map's frame"},
    {"goal", "X,Y", "with --map: the goal in metres, in the map's frame"},
    {"runs", "N", "number of runs (default 1, at most 1000)"},
    {"seed", "S", "seed of the first run; run k uses S + k (default 1)"},
    {"cycles", "N", "cycles per run at most (default: the scenario's time limit)"},
    {"config", "FILE", "configuration file (default: the built-in defaults)"},
    {"json", "FILE", "write the machine-readable report to FILE"},
    {"svg", "DIR",
     "write pictures into DIR (created if missing): each run, its steps' local windows, the "
     "batch"},
    {"trace", "FILE", "write every cycle of every run to FILE as JSON lines"},
    {"record", "FILE", "write the run's flight recording to FILE (one run; socnav_replay FILE)"},
    {"events", nullptr, "print the supervisor's events of the last run"},
    {"compare", nullptr,
     "run each seed with the design and its baselines (path_only, awareness_ignored, all_aware, "
     "continuous, no_walker_guard) and print them side by side with paired differences"},
    {"realtime", nullptr,
     "one run paced in real time (as on the robot) until SIGINT or SIGTERM, or --cycles"},
    {"command", "HOST:PORT",
     "with --realtime: the command channel (UDP) to take goals from, as socnav_fw does; "
     "without it the scenario's goal is sent at the start"},
};

volatile std::sig_atomic_t g_stop_requested = 0;
void request_stop(int) {
  g_stop_requested = 1;
}

socnav::drivers::udp::UdpCommandLink g_command_link;

// Static storage: the session holds the world, the firmware and their buffers.
// Made before the session, so that they outlive the camera worker that uses them.
socnav::app::CameraFinders g_finders;
fw::SimSession g_session;
// Per planner compared (the design first), per run.
std::array<std::array<fw::SimRunResult, kMaxRuns>, fw::kComparedPlanners.size()> g_results;
sim::ScenarioTemplate g_scenario;
fw::TraceFile g_trace;
fw::TimeStrip g_strip;  // --svg: each run's Fig. 7

// The report's base block: the link of the last batch (the design's), and its drives as the
// last run left them.
class SimBaseSection final : public fw::ReportSection {
 public:
  void write(fw::JsonWriter& json) const override {
    const fw::SimBaseLink& link = g_session.base_link();
    fw::begin_base_block(json, link.through_canopen() ? "canopen" : "direct",
                         link.through_canopen() ? &link.master() : nullptr);
    json.end_object();
  }
};

// "X,Y" in metres.
bool parse_point(const char* text, const char* option, double& x, double& y) {
  char* end = nullptr;
  x = std::strtod(text, &end);
  if (end == text || *end != ',') {
    std::fprintf(stderr, "socnav_sim: --%s '%s': expected X,Y in metres\n", option, text);
    return false;
  }
  const char* second = end + 1;
  y = std::strtod(second, &end);
  if (end == second || *end != '\0' || !std::isfinite(x) || !std::isfinite(y)) {
    std::fprintf(stderr, "socnav_sim: --%s '%s': expected X,Y in metres\n", option, text);
    return false;
  }
  return true;
}

void print_run_row(const fw::SimRunResult& r) {
  const fw::RunMetrics& m = r.metrics;
  std::printf("%5" PRIu64 " %4u/%-4u %-4s %7" PRIu64 " %10u %6u %7" PRIu64 " %8.2f %9s\n", r.seed,
              r.people_looking, r.people, m.reached_goal ? "yes" : "no", r.cycles,
              m.collisions_robot + m.collisions_walker, m.wall_contacts, r.stopped_cycles,
              m.path_length_m, fw::FigureText("%.2f", m.min_person_distance_m).text);
}

// One run paced in real time on the monotonic clock, the world stepped between cycles, goals
// from the operator's channel when there is one. Returns the exit status (0: ran).
int run_realtime(const sim::Scenario& scenario, std::uint64_t seed, std::uint64_t max_cycles,
                 const fw::Config& config, const char* command, fw::SimRunResult& result) {
  if (auto status = g_session.begin_run(scenario, seed); !status) {
    std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
    return 2;
  }
  if (!fw::enter_realtime_if_asked("socnav_sim", config)) return 2;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (command != nullptr) {
    std::printf("socnav_sim: real time, commands on %s:%u (SIGINT or SIGTERM stops)\n",
                config.command.address.c_str(), g_command_link.port());
  } else {
    std::printf("socnav_sim: real time, the scenario's goal sent at the start\n");
  }
  std::fflush(stdout);
  const socnav::hal::MonotonicClock clock;
  fw::RealTimePacer pacer(clock, socnav::hal::us_to_ns(config.loop.period_us));
  g_session.start_result(result);
  for (std::uint64_t cycle = 0; !g_stop_requested && (max_cycles == 0 || cycle < max_cycles);
       ++cycle) {
    g_session.run_cycle(result, pacer.wait_for_next_cycle());
  }
  g_session.finish_result(result);
  (void)g_session.base_link().stop(g_session.world().now_ns());
  g_command_link.close();
  return 0;
}

// One batch of runs of one planner: the session initialised for its configuration (and the
// scenario's map loaded), then each seed in turn. Returns the exit status (0: ran).
struct Batch {
  std::string_view planner = "default";
  std::uint64_t runs = 1;
  std::uint64_t seed = 1;
  std::uint64_t max_cycles = 0;
  const char* svg_dir = nullptr;
  bool realtime = false;
  const char* command = nullptr;
  fw::TraceFile* trace = nullptr;
  bool print_rows = true;
  std::span<fw::SimRunResult> results;
};

int run_batch(const fw::Config& config, const Batch& batch, fw::PlannerReport& planner) {
  if (auto status = g_session.init(config, batch.command != nullptr ? &g_command_link : nullptr,
                                   g_finders.faces.get(), g_finders.people.get());
      !status) {
    std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
    return 2;
  }
  if (!g_scenario.map_file.empty()) {
    const char* path = g_scenario.map_file.c_str();
    auto loaded = g_session.load_map_file(path);
    if (!loaded) {
      std::fprintf(stderr, "socnav_sim: %s\n", loaded.error().message.c_str());
      return 2;
    }
    const auto& grid = g_session.firmware().navigation().grid();
    std::printf("map %s%s\n  %s\n  %ux%u planning cells of %.2f m\n", path,
                loaded.value().image_path_rewritten ? " (image found beside the YAML)" : "",
                socnav::planner::describe_map(loaded.value()).c_str(), grid.width(), grid.height(),
                grid.resolution_m());
  }
  if (batch.print_rows) {
    std::printf("%5s %9s %-4s %7s %10s %6s %7s %8s %9s\n", "seed", "aware", "goal", "cycles",
                "collisions", "walls", "held", "path_m", "closest_m");
  }
  socnav::app::BatchProgress progress("socnav_sim", batch.realtime ? 1 : batch.runs);
  for (std::uint64_t k = 0; k < batch.runs; ++k) {
    const std::uint64_t seed = batch.seed + k;
    auto scenario = g_session.scenario(g_scenario, seed);
    if (!scenario) {
      std::fprintf(stderr, "socnav_sim: %s\n", scenario.error().message.c_str());
      return 2;
    }
    if (g_session.crowd_left_out() > 0) {
      std::fprintf(stderr,
                   "socnav_sim: run %" PRIu64
                   ": %u recorded people left out (more about "
                   "at once than the world's %zu person slots)\n",
                   k, g_session.crowd_left_out(), sim::Scenario::kMaxPeople);
    }
    fw::SimRunResult& result = batch.results[k];
    if (batch.svg_dir != nullptr) {
      // A panel a planning step: one cell at the robot's speed.
      g_strip.begin(g_session, config.planner.resolution_m / config.robot.max_speed_mps,
                    batch.trace);
      g_session.set_trace_sink(&g_strip, static_cast<std::uint32_t>(k), batch.planner);
    } else {
      g_session.set_trace_sink(batch.trace, static_cast<std::uint32_t>(k), batch.planner);
    }
    if (batch.realtime) {
      if (auto status =
              run_realtime(scenario.value(), seed, batch.max_cycles, config, batch.command, result);
          status != 0) {
        return status;
      }
    } else if (auto status = g_session.run(scenario.value(), seed, batch.max_cycles, result);
               !status) {
      // An unreachable goal or a start in an obstacle: said before the robot moves.
      std::fprintf(stderr, "socnav_sim: run %" PRIu64 ": %s\n", k, status.error().message.c_str());
      return 2;
    }
    progress.finish();  // the row goes where the progress line was
    if (batch.print_rows) print_run_row(result);
    std::fflush(stdout);
    progress.update(k + 1);
    planner.add(g_session.firmware().planner_report());
    if (batch.svg_dir != nullptr) {
      char path[512];
      // The design's pictures as without --compare; a baseline's named after it.
      const bool design = batch.planner == fw::kComparedPlanners[0];
      const auto picture = [&](const char* suffix) {
        std::snprintf(path, sizeof path, "%s/%.*s%srun_%03" PRIu64 "_seed_%" PRIu64 "%s.svg",
                      batch.svg_dir, design ? 0 : static_cast<int>(batch.planner.size()),
                      batch.planner.data(), design ? "" : "_", k, seed, suffix);
        return path;
      };
      if (auto status = fw::write_run_svg(picture(""), g_session, result); !status) {
        std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
        return 1;
      }
      if (auto status = g_strip.write_svg(picture("_steps"), result); !status) {
        std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
        return 1;
      }
    }
  }
  progress.finish();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("socnav_sim", "Runs the socnav firmware against the simulated world.", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  std::uint64_t runs = 0, seed = 0, max_cycles = 0;
  if (!cli.number("runs", 1, 1, kMaxRuns, runs) || !cli.number("seed", 1, 0, UINT32_MAX, seed) ||
      !cli.number("cycles", 0, 1, 100'000'000, max_cycles)) {
    return 2;
  }
  const char* scenario_name = cli.text("scenario", "paper");

  fw::Config config;
  if (const char* path = cli.text("config", nullptr)) {
    auto loaded = fw::load_config_file(path);
    if (!loaded) {
      std::fprintf(stderr, "socnav_sim: %s\n", loaded.error().message.c_str());
      return 2;
    }
    config = loaded.value();
  }
  const char* map_path = cli.text("map", nullptr);
  if (map_path == nullptr && (cli.has("start") || cli.has("goal"))) {
    std::fprintf(stderr, "socnav_sim: --start and --goal go with --map\n");
    return 2;
  }
  if (map_path != nullptr) {
    // A map run has nobody about: a scenario given with it would be ignored, and the run would
    // look like one with its people.
    if (cli.has("scenario")) {
      std::fprintf(stderr,
                   "socnav_sim: --scenario and --map do not go together: a map run has no people "
                   "(for people on a map, name the map in a scenario file: map: {file: ...})\n");
      return 2;
    }
    if (!cli.has("start") || !cli.has("goal")) {
      std::fprintf(stderr, "socnav_sim: --map needs --start X,Y and --goal X,Y\n");
      return 2;
    }
    double start_x = 0, start_y = 0;
    if (!parse_point(cli.text("start", ""), "start", start_x, start_y) ||
        !parse_point(cli.text("goal", ""), "goal", g_scenario.goal.x_m, g_scenario.goal.y_m)) {
      return 2;
    }
    (void)g_scenario.name.assign("map");
    g_scenario.robot_start = {start_x, start_y, 0.0};
    g_scenario.time_limit_ns = 0;  // from the straight line
    if (!g_scenario.map_file.assign(map_path)) {
      std::fprintf(stderr, "socnav_sim: --map: the path is too long\n");
      return 2;
    }
  } else if (auto found = fw::find_scenario(scenario_name); !found) {
    std::fprintf(stderr, "socnav_sim: %s\n", found.error().message.c_str());
    return 2;
  } else {
    g_scenario = found.value();
  }
  scenario_name = g_scenario.name.c_str();
  const char* svg_dir = cli.text("svg", nullptr);
  if (svg_dir != nullptr && mkdir(svg_dir, 0755) != 0 && errno != EEXIST) {
    std::fprintf(stderr, "socnav_sim: %s: cannot create: %s\n", svg_dir, std::strerror(errno));
    return 2;
  }
  const bool realtime = cli.has("realtime");
  const char* command = cli.text("command", nullptr);
  if (command != nullptr && !realtime) {
    std::fprintf(stderr, "socnav_sim: --command goes with --realtime\n");
    return 2;
  }
  if (realtime && cli.has("compare")) {
    std::fprintf(stderr, "socnav_sim: --compare runs batches, not --realtime\n");
    return 2;
  }
  if (realtime && runs != 1) {
    std::fprintf(stderr, "socnav_sim: --realtime runs one run\n");
    return 2;
  }
  const char* record_path = cli.text("record", nullptr);
  if (record_path != nullptr) {
    if (runs != 1 || cli.has("compare")) {
      std::fprintf(stderr, "socnav_sim: --record writes one run: --runs 1, without --compare\n");
      return 2;
    }
    // The ring holds the whole run, so that the recording replays from its start: the run's
    // time limit (--cycles, the scenario's, or the route's), at most the recorder's 600 s.
    const double period_s = config.loop.period_us * 1e-6;
    const double straight_m = std::hypot(g_scenario.goal.x_m - g_scenario.robot_start.x_m,
                                         g_scenario.goal.y_m - g_scenario.robot_start.y_m);
    const double run_s = max_cycles > 0 ? static_cast<double>(max_cycles) * period_s
                         : g_scenario.time_limit_ns > 0
                             ? socnav::hal::ns_to_s(g_scenario.time_limit_ns)
                             : fw::route_time_limit_s(straight_m, config.robot.max_speed_mps);
    config.recorder.seconds = static_cast<std::uint32_t>(
        std::clamp(std::ceil(run_s) + 1.0, static_cast<double>(config.recorder.seconds), 600.0));
  }
  if (command != nullptr) {
    // The channel binds where the operator's client will send: HOST:PORT, IPv4. The
    // configuration's own checks then apply (off loopback it needs command.secret).
    std::string_view host;
    std::uint16_t port = 0;
    if (!socnav::drivers::net::parse_ipv4_endpoint(command, host, port)) {
      std::fprintf(stderr, "socnav_sim: --command '%s': expected HOST:PORT (IPv4)\n", command);
      return 2;
    }
    config.command.address.assign(host);
    config.command.port = port;
    if (const auto problem = fw::cross_check(config); !problem.empty()) {
      std::fprintf(stderr, "socnav_sim: --command %s: %s\n", command, problem.c_str());
      return 2;
    }
    if (auto opened = g_command_link.open(config.command.address.view(), port); !opened) {
      std::fprintf(stderr, "socnav_sim: %s\n", opened.error().message.c_str());
      return 3;
    }
  }
  // The camera model's stand-in for a person detector is the session's own.
  fw::PerceptionConfig learned = config.perception;
  if (learned.people_finder == fw::PeopleFinderKind::kCameraModel) {
    learned.people_finder = fw::PeopleFinderKind::kNone;
  }
  auto finders = socnav::app::make_camera_finders(learned);
  if (!finders) {
    std::fprintf(stderr, "socnav_sim: %s\n", finders.error().message.c_str());
    return 2;
  }
  g_finders = std::move(finders.value());

  if (!g_scenario.crowd.file.empty()) {
    if (auto loaded = g_session.load_crowd(g_scenario.crowd); !loaded) {
      std::fprintf(stderr, "socnav_sim: %s\n", loaded.error().message.c_str());
      return 2;
    }
    const fw::RecordedCrowd& crowd = g_session.crowd();
    std::printf("crowd %s: %zu people from %.1f s to %.1f s of the recording\n",
                g_scenario.crowd.file.c_str(), crowd.people(), crowd.first_s(), crowd.last_s());
  }
  if (const char* trace_path = cli.text("trace", nullptr)) {
    if (auto opened = g_trace.open(trace_path, config.stage_table()); !opened) {
      std::fprintf(stderr, "socnav_sim: %s\n", opened.error().message.c_str());
      return 2;
    }
  }

  std::printf("socnav_sim: scenario %s, %" PRIu64 " run(s) from seed %" PRIu64 ", target %.*s\n",
              scenario_name, runs, seed, static_cast<int>(fw::kTargetName.size()),
              fw::kTargetName.data());
  Batch batch;
  batch.runs = runs;
  batch.seed = seed;
  batch.max_cycles = max_cycles;
  batch.svg_dir = svg_dir;
  batch.realtime = realtime;
  batch.command = command;
  batch.trace = cli.has("trace") ? &g_trace : nullptr;
  const bool compare = cli.has("compare");
  // The baselines first, the design last: the timing, memory and event reports are the design's.
  std::array<fw::ComparedPlanner, fw::kComparedPlanners.size()> compared;
  fw::PlannerReport planner;  // the design's, summed over its runs
  for (std::size_t i = compare ? fw::kComparedPlanners.size() : 1; i-- > 0;) {
    const std::string_view name = fw::kComparedPlanners[i];
    batch.planner = name;
    batch.results = {g_results[i].data(), static_cast<std::size_t>(runs)};
    batch.print_rows = !compare;
    if (compare) std::printf("planner %.*s\n", static_cast<int>(name.size()), name.data());
    fw::PlannerReport planner_runs;
    if (const int status = run_batch(fw::planner_config(config, name), batch, planner_runs);
        status != 0) {
      return status;
    }
    if (i == 0) planner = planner_runs;
    compared[i] = {name, batch.results, fw::summarise(batch.results)};
  }
  if (record_path != nullptr) {
    if (auto written = fw::write_recording(record_path, g_session.firmware()); !written) {
      std::fprintf(stderr, "socnav_sim: %s\n", written.error().message.c_str());
      return 1;
    }
    const fw::FlightRecorder& recorder = g_session.firmware().recorder();
    std::printf("flight recording %s: %" PRIu64 " frames, %zu bytes, largest frame %zu bytes\n",
                record_path, recorder.frames(), recorder.used_bytes(),
                recorder.largest_frame_bytes());
  }
  if (auto closed = g_trace.close(); !closed) {
    std::fprintf(stderr, "socnav_sim: %s\n", closed.error().message.c_str());
    return 1;
  }
  const fw::NavigationSummary& nav = compared[0].summary;
  std::printf("\nnavigation: reached goal %" PRIu64 "/%" PRIu64 ", person collisions %" PRIu64
              " (%" PRIu64 " driven into by the robot, %" PRIu64
              " by walkers), wall contacts %" PRIu64,
              nav.reached_goal, nav.runs, nav.collisions, nav.collisions_driven,
              nav.collisions_walker, nav.wall_contacts);
  if (nav.reached_goal > 0) {
    std::printf(
        ", waiting %s m from aware people (%s when the robot knew it, %s before) and "
        "%s m from non-aware",
        fw::FigureText("%.2f", nav.wait_distance_aware_mean_m).text,
        fw::FigureText("%.2f", nav.wait_distance_aware_known_mean_m).text,
        fw::FigureText("%.2f", nav.wait_distance_aware_unknown_mean_m).text,
        fw::FigureText("%.2f", nav.wait_distance_non_aware_mean_m).text);
    std::printf(", steps %.2f +/- %.2f (%.1f s)\n", nav.steps_mean, nav.steps_std,
                nav.time_to_goal_mean_s);
  } else {
    std::printf(", steps n/a\n");
  }
  std::printf(
      "proximity: closest %s m (runs' mean %s), closest to each person while unaware "
      "%s m; time with the nearest person intimate %.1f %%, personal %.1f %%, social "
      "%.1f %%; standing %.1f s a run\n",
      fw::FigureText("%.2f", nav.min_person_distance_m).text,
      fw::FigureText("%.2f", nav.min_person_distance_mean_m).text,
      fw::FigureText("%.2f", nav.closest_unaware_approach_mean_m).text,
      100.0 * nav.proxemic_share[0], 100.0 * nav.proxemic_share[1], 100.0 * nav.proxemic_share[2],
      nav.wait_time_mean_s);
  std::printf("awareness: the robot's G equals the true G in %s %% of person-cycles; %" PRIu64
              " people became aware, the robot learnt it of %" PRIu64,
              fw::FigureText("%.1f", 100.0 * nav.awareness_agreement).text, nav.people_aware,
              nav.people_aware_learnt);
  if (nav.people_aware_learnt > 0) {
    std::printf(", %.1f s after their true G turned +1 on average\n", nav.awareness_delay_mean_s);
  } else {
    std::printf("\n");
  }
  {
    const fw::PoseError& e = nav.estimate_error;
    const fw::PoseError& o = nav.odometry_error;
    std::printf(
        "pose against the truth: mean %s m, p95 %s m, max %s m, heading p95 %s deg, max %s deg; "
        "lost %" PRIu64
        " cycles (raw odometry: mean %s m, p95 %s m, max %s m, heading p95 %s "
        "deg)\n",
        fw::FigureText("%.3f", e.position_m.mean()).text,
        fw::FigureText("%.3f", e.position_m.percentile(0.95)).text,
        fw::FigureText("%.3f", e.position_m.max()).text,
        fw::FigureText("%.2f", e.heading_deg.percentile(0.95)).text,
        fw::FigureText("%.2f", e.heading_deg.max()).text, nav.lost_cycles,
        fw::FigureText("%.3f", o.position_m.mean()).text,
        fw::FigureText("%.3f", o.position_m.percentile(0.95)).text,
        fw::FigureText("%.3f", o.position_m.max()).text,
        fw::FigureText("%.2f", o.heading_deg.percentile(0.95)).text);
    std::printf("localised within %.1f m of the truth in %" PRIu64 "/%" PRIu64
                " runs, after %s s on average, %s s at most\n",
                fw::RunMetrics::kFoundM, nav.localised_runs, nav.runs,
                fw::FigureText("%.1f", nav.localised_at_mean_s).text,
                fw::FigureText("%.1f", nav.localised_at_max_s).text);
  }
  if (!g_scenario.faults.empty()) {
    std::printf("faults: on for %.1f s; meanwhile %" PRIu64
                " contacts, the robot moving %.1f s; "
                "supervisor stops (recovered):",
                nav.fault_time_s, nav.fault_contacts, nav.fault_moving_s);
    for (std::size_t k = 0; k < fw::kStopReasonCount; ++k) {
      if (nav.stops[k] == 0) continue;
      std::printf(" %s %" PRIu64 " (%" PRIu64 ")", fw::to_string(static_cast<fw::StopReason>(k)),
                  nav.stops[k], nav.recoveries[k]);
    }
    std::printf("\n");
  }
  const auto& navigation = g_session.firmware().navigation();
  const auto& grid_path = navigation.grid_path();
  std::printf("global path of the last run: %zu moves, %.2f m smoothed (%s); MDP residual %.2g\n",
              grid_path.empty() ? 0 : grid_path.size() - 1, navigation.path().length_m,
              socnav::planner::to_string(navigation.path().smoothing),
              navigation.mdp().stats().residual);
  if (cli.has("events")) {
    const auto& events = g_session.firmware().events().events();
    std::printf("\nevents of the last run (%zu):\n", events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      std::printf("  %8.3fs %-7s %s (x%u)\n", socnav::hal::ns_to_s(events[i].stamp_ns),
                  socnav::hal::to_string(events[i].severity), events[i].text.c_str(),
                  events[i].repeats + 1);
    }
  }
  if (compare) fw::print_comparison({compared.data(), compared.size()}, stdout);
  if (svg_dir != nullptr) {
    char path[512];
    std::snprintf(path, sizeof path, "%s/batch.svg", svg_dir);
    if (auto status = fw::write_batch_svg(path, {compared.data(), compare ? compared.size() : 1},
                                          scenario_name);
        !status) {
      std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
      return 1;
    }
  }
  std::printf("\n");
  const fw::GazeReport gaze = g_session.firmware().gaze_report();
  const fw::BaseIoReport base_io = g_session.firmware().base_io_report();
  fw::print_timing_report(g_session.firmware().executive(), stdout, &planner, &gaze, &base_io);
  fw::print_memory_report(fw::memory_figures(g_session.firmware()), stdout);

  if (const char* json_path = cli.text("json", nullptr)) {
    fw::ReportContents report;
    report.program = "socnav_sim";
    report.firmware = &g_session.firmware();
    const fw::NavigationSection navigation_only(nav);
    const fw::ComparisonSection comparison({compared.data(), compared.size()});
    report.section =
        compare ? static_cast<const fw::ReportSection*>(&comparison) : &navigation_only;
    const SimBaseSection base_section;
    report.base = &base_section;
    report.planner = &planner;
    report.scenario = scenario_name;
    report.seed = seed;
    report.host_stub_bytes = sizeof(sim::SimWorld);
    report.host_stub_heap_allocations = g_session.world_heap_allocations();
    if (auto status = fw::write_report_file(json_path, report); !status) {
      std::fprintf(stderr, "socnav_sim: %s\n", status.error().message.c_str());
      return 1;
    }
  }
  return 0;
}
