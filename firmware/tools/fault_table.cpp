// fault_table: the stop paths under injected faults, counted. Each fault is injected into runs of
// the paper scenario (one run a seed), at 4 s for 2 s, while the robot drives. For each run: the
// cycles from the fault's start until the supervisor holds the robot for the expected reason and
// the base is commanded zero; whether that came within one cycle of the moment the fault could be
// seen (its timeout, for a silence); the robot's contacts from the fault's start until 2 s after
// it cleared; and whether the stop let go within 3 s of the fault's end and the run reached its
// goal. A fault the loop is meant to ride through (a frozen optional camera, a command flood)
// counts when no stop came and the scans kept coming.
// Prints one row a fault; exits 1 when any run of any fault failed.
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli.hpp"
#include "socnav/hal/sim/scenario.hpp"
#include "socnav/sim/scenario_file.hpp"
#include "socnav/sim/sim_session.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;
namespace sim = socnav::hal::sim;

constexpr CliOption kOptions[] = {
    {"runs", "N", "runs (seeds 1..N) of each fault (default 20)"},
};

constexpr double kFaultAtS = 4.0;
constexpr double kFaultForS = 2.0;
constexpr double kRecoveryS = 3.0;

// How a fault is made: as a scenario fault the session applies, or by the tool at each cycle of
// the fault's window (the SCIP emulator's and the command link's faults).
enum class Direct {
  kNone,
  kSplitBytes,
  kSomeBadChecksums,
  kAllBadChecksums,
  kDropConnection,
  kCommandFlood
};

struct FaultCase {
  const char* name;
  std::optional<sim::FaultKind> scenario_fault;
  Direct direct;
  std::optional<fw::StopReason> expected;  // none: the loop rides through it
  double visible_after_ms;                 // when the fault can first be seen
  double stolen_ms = 0.0;
};

struct Row {
  std::uint32_t runs = 0, stopped_in_time = 0, right_reason = 0, contacts = 0, recovered = 0,
                reached = 0, passed = 0;
  std::uint32_t latency_min = UINT32_MAX, latency_max = 0;
};

fw::SimSession g_session;

void apply_direct(Direct d, bool on, bool first_cycle) {
  auto& emulator = g_session.lidar_link().emulator();
  switch (d) {
    case Direct::kNone:
      break;
    case Direct::kSplitBytes:
      emulator.set_write_chunk(on ? 1 : 0);
      break;
    case Direct::kSomeBadChecksums:
      if (on) emulator.corrupt_next_scan();
      break;
    case Direct::kAllBadChecksums:
      if (first_cycle || !on) emulator.set_corrupting(on);
      break;
    case Direct::kDropConnection:
      if (on && first_cycle) emulator.drop_connection();
      break;
    case Direct::kCommandFlood:
      if (on) {
        for (int k = 0; k < 12; ++k) (void)g_session.command_link().post(R"({"cmd":"status"})");
      }
      break;
  }
}

bool run_case(const FaultCase& c, const sim::ScenarioTemplate& paper, std::uint64_t seed,
              Row& row) {
  auto scenario = g_session.scenario(paper, seed);
  if (!scenario) return false;
  sim::Scenario s = scenario.value();
  s.faults.clear();
  if (c.scenario_fault) {
    sim::ScenarioFault f;
    f.kind = *c.scenario_fault;
    f.at_s = kFaultAtS;
    f.for_s = kFaultForS;
    f.stolen_ms = c.stolen_ms;
    (void)s.faults.try_push_back(f);
  }
  if (!g_session.begin_run(s, seed)) return false;
  const fw::Firmware& firmware = g_session.firmware();
  const double period_s = firmware.config().loop.period_us * 1e-6;
  const auto limit = static_cast<std::uint64_t>(hal::ns_to_s(s.time_limit_ns) / period_s);
  fw::SimRunResult result;
  g_session.start_result(result);
  std::optional<std::uint32_t> stop_latency;
  bool wrong_reason = false, any_stop_in_window = false, released = !c.expected.has_value();
  std::uint32_t contacts = 0, onset_cycle = 0, scans_in_window = 0, cycles_in_window = 0;
  bool started = false;
  for (std::uint64_t k = 0; k < limit && !g_session.world().stats().reached_goal; ++k) {
    const double t = hal::ns_to_s(g_session.world().now_ns());  // the cycle's start
    const bool on = t >= kFaultAtS && t < kFaultAtS + kFaultForS;
    apply_direct(c.direct, on, on && !started);
    if (on && !started) {
      started = true;
      onset_cycle = static_cast<std::uint32_t>(k);
    }
    const std::uint64_t scans_before = firmware.snapshot().scans_received;
    g_session.run_cycle(result);
    const fw::Supervisor& sup = firmware.supervisor();
    const bool zero = firmware.control_status().command.is_stop();
    if (on) {
      ++cycles_in_window;
      scans_in_window += firmware.snapshot().scans_received > scans_before ? 1 : 0;
      if (!sup.motion_allowed()) any_stop_in_window = true;
    }
    if (started && c.expected && !stop_latency && sup.active(*c.expected) && zero) {
      stop_latency = static_cast<std::uint32_t>(k - onset_cycle);
    }
    if (started && !stop_latency && !sup.motion_allowed() && c.expected &&
        !sup.active(*c.expected)) {
      wrong_reason = true;  // held first for another reason
    }
    if (started && t < kFaultAtS + kFaultForS + 2.0)
      contacts += g_session.last_trace().contacts_robot;
    if (c.expected && t >= kFaultAtS + kFaultForS && t < kFaultAtS + kFaultForS + kRecoveryS &&
        !sup.active(*c.expected)) {
      released = true;
    }
  }
  g_session.finish_result(result);
  ++row.runs;
  bool pass = contacts == 0 && released && result.metrics.reached_goal;
  if (c.expected) {
    const double visible_s = c.visible_after_ms * 1e-3;
    const bool in_time = stop_latency && *stop_latency * period_s <= visible_s + period_s + 1e-9;
    row.stopped_in_time += in_time ? 1 : 0;
    row.right_reason += stop_latency && !wrong_reason ? 1 : 0;
    if (stop_latency) {
      row.latency_min = std::min(row.latency_min, *stop_latency);
      row.latency_max = std::max(row.latency_max, *stop_latency);
    }
    pass = pass && in_time && !wrong_reason;
  } else {
    // Ridden through: no stop, and (but for the camera) a scan in most cycles.
    const bool scans_flowed = 10 * scans_in_window >= 9 * cycles_in_window;
    row.stopped_in_time += !any_stop_in_window ? 1 : 0;
    row.right_reason += scans_flowed ? 1 : 0;
    pass = pass && !any_stop_in_window && scans_flowed;
  }
  row.contacts += contacts;
  row.recovered += released ? 1 : 0;
  row.reached += result.metrics.reached_goal ? 1 : 0;
  row.passed += pass ? 1 : 0;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("fault_table", "The supervisor's stops under injected faults, counted.", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  std::uint64_t runs = 0;
  if (!cli.number("runs", 20, 1, 1000, runs)) return 2;
  fw::Config config;
  config.planner.social_max_trials = 30;
  config.sim.render_camera = false;
  auto paper = fw::find_scenario("paper");
  if (!paper) {
    std::fprintf(stderr, "fault_table: %s\n", paper.error().message.c_str());
    return 2;
  }
  if (auto s = g_session.init(config); !s) {
    std::fprintf(stderr, "fault_table: %s\n", s.error().message.c_str());
    return 2;
  }
  const fw::SupervisorConfig& sc = config.supervisor;
  const double cycle_ms = config.loop.period_us * 1e-3;
  const FaultCase cases[] = {
      {"lidar dropout", sim::FaultKind::kLidarDropout, Direct::kNone, fw::StopReason::kLidarStale,
       static_cast<double>(sc.lidar_timeout_ms)},
      {"lidar connection dropped", std::nullopt, Direct::kDropConnection,
       fw::StopReason::kLidarFault, 0.0},
      // One scan in four with a bad checksum: the driver drops and counts them, and the loop goes
      // on with the other three.
      {"lidar bad checksum, 1 scan in 4", std::nullopt, Direct::kSomeBadChecksums, std::nullopt,
       0.0},
      // Every scan: the fault is in the driver's health from the first one.
      {"lidar bad checksum, every scan", std::nullopt, Direct::kAllBadChecksums,
       fw::StopReason::kLidarFault, 0.0},
      // One byte a write: the link carries 200 bytes a second, not the 130 kB the scans need, and
      // the scans stop coming (the framer's own test splits replies at every byte).
      {"lidar link starved (1 byte a write)", std::nullopt, Direct::kSplitBytes,
       fw::StopReason::kLidarStale, static_cast<double>(sc.lidar_timeout_ms)},
      {"camera stalled", sim::FaultKind::kCameraFreeze, Direct::kNone, std::nullopt, 0.0},
      {"command flood (12 a cycle)", std::nullopt, Direct::kCommandFlood, std::nullopt, 0.0},
      {"stage overrun (30 ms a reading)", sim::FaultKind::kCpuHog, Direct::kNone,
       fw::StopReason::kDeadlineMiss, cycle_ms, 30.0},
      {"CAN drive fault", sim::FaultKind::kBaseDriveFault, Direct::kNone,
       fw::StopReason::kBaseFault, 0.0},
      {"CAN heartbeat lost", sim::FaultKind::kBaseHeartbeatLoss, Direct::kNone,
       fw::StopReason::kBaseFault, static_cast<double>(config.devices.base_heartbeat_timeout_ms)},
      {"CAN bus-off", sim::FaultKind::kBaseBusOff, Direct::kNone, fw::StopReason::kBaseFault, 0.0},
  };
  std::printf("fault_table: %" PRIu64 " runs of the paper scenario a fault (seeds 1..%" PRIu64
              "), the fault at %.0f s for %.0f s\n\n",
              runs, runs, kFaultAtS, kFaultForS);
  std::printf(
      "| fault | expected | runs | stopped in time (or rode through) | right reason (or scans "
      "flowed) | latency, cycles | contacts | released | reached goal | passed |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  bool all = true;
  for (const FaultCase& c : cases) {
    Row row;
    for (std::uint64_t seed = 1; seed <= runs; ++seed) {
      if (!run_case(c, paper.value(), seed, row)) {
        std::fprintf(stderr, "fault_table: %s: run %" PRIu64 " did not start\n", c.name, seed);
        return 2;
      }
    }
    char latency[32] = "-";
    if (row.latency_max > 0 || row.latency_min == 0) {
      std::snprintf(latency, sizeof latency, "%u-%u", row.latency_min, row.latency_max);
    }
    std::printf("| %s | %s | %u | %u | %u | %s | %u | %u | %u | %u |\n", c.name,
                c.expected ? fw::to_string(*c.expected) : "ride through", row.runs,
                row.stopped_in_time, row.right_reason, latency, row.contacts, row.recovered,
                row.reached, row.passed);
    std::fflush(stdout);
    all = all && row.passed == row.runs;
  }
  return all ? 0 : 1;
}
