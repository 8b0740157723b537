// socnav_fw: the robot program. Reads the configuration, opens the devices it names, and runs the
// loop in real time until stopped (SIGINT / SIGTERM) or for --cycles cycles. A device that cannot
// be opened is named, and the program exits non-zero without moving anything.
#include <csignal>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "cli.hpp"
#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"
#include "socnav/firmware/config_file.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/report_file.hpp"
#include "socnav/firmware/pacer.hpp"
#include "socnav/firmware/sim_session.hpp"
#include "socnav/firmware/timing_report.hpp"
#include "socnav/hal/realtime.hpp"
#include "socnav/hal/sim/scenario.hpp"
#include "socnav/hal/sim/sim_world.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;
namespace sim = socnav::hal::sim;
namespace drivers = socnav::drivers;

constexpr int kExitConfig = 2;
constexpr int kExitDevice = 3;

constexpr CliOption kOptions[] = {
    {"config", "FILE", "configuration file (YAML); required"},
    {"print-config", nullptr, "print the default configuration with its documentation and exit"},
    {"cycles", "N", "stop after N cycles (default: run until SIGINT or SIGTERM)"},
    {"json", "FILE", "write the timing and memory report to FILE on exit"},
};

volatile std::sig_atomic_t g_stop_requested = 0;
void request_stop(int) { g_stop_requested = 1; }

hal::MonotonicClock g_timing_clock;
sim::SimWorld g_world;  // used when the configuration names the simulated devices

// Connects to the configured lidar and waits (bounded: start-up, not the loop) until it streams.
bool lidar_streams(const fw::DeviceConfig& d) {
  drivers::hokuyo::HokuyoConfig config;
  config.address = d.lidar_host.view();
  config.port = static_cast<std::uint16_t>(d.lidar_port);
  static drivers::hokuyo::HokuyoLidar lidar;
  if (auto s = lidar.init(config, g_timing_clock); !s) {
    std::fprintf(stderr, "socnav_fw: lidar: driver 'hokuyo_scip': %s\n", s.error().message.c_str());
    return false;
  }
  const hal::TimeNs give_up = g_timing_clock.now_ns() + 3 * hal::kNsPerS;
  while (!lidar.streaming() && g_timing_clock.now_ns() < give_up) {
    lidar.service();
    if (lidar.phase() == drivers::hokuyo::HokuyoLidar::Phase::kPaused) break;  // it failed
    hal::sleep_until_monotonic_ns(g_timing_clock.now_ns() + hal::kNsPerMs);
  }
  const bool ok = lidar.streaming();
  if (!ok) {
    const std::string_view problem = lidar.last_error().empty() ? "no reply" : lidar.last_error();
    std::fprintf(stderr, "socnav_fw: lidar: driver 'hokuyo_scip' at %s:%u does not stream: %.*s\n",
                 d.lidar_host.c_str(), d.lidar_port, static_cast<int>(problem.size()),
                 problem.data());
  }
  lidar.shutdown();
  return ok;
}

// Says which configured devices this build cannot open. Returns how many.
int report_unavailable(const fw::DeviceConfig& d) {
  int missing = 0;
  if (d.lidar_driver == "hokuyo_scip" && !lidar_streams(d)) ++missing;
  if (d.camera_driver == "openni2") {
    std::fprintf(stderr,
                 "socnav_fw: camera: driver 'openni2' (device '%s') is not available in this "
                 "build; set devices.camera.driver to none to track people by laser alone\n",
                 d.camera_uri.empty() ? "first found" : d.camera_uri.c_str());
    ++missing;
  }
  if (d.base_driver == "canopen") {
    std::fprintf(stderr,
                 "socnav_fw: base: driver 'canopen' (node %u on %s) is not available in this "
                 "build\n",
                 d.base_node_id, d.base_can_interface.c_str());
    ++missing;
  }
  return missing;
}

bool uses_sim(const fw::DeviceConfig& d) {
  return d.lidar_driver == "sim" || d.camera_driver == "sim" || d.base_driver == "sim";
}
bool all_sim(const fw::DeviceConfig& d) {
  return d.lidar_driver == "sim" && d.base_driver == "sim" &&
         (d.camera_driver == "sim" || d.camera_driver == "none");
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("socnav_fw", "The socnav robot firmware: runs the control loop on the configured devices.",
          kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : kExitConfig;
  if (cli.has("print-config")) {
    fw::print_config(fw::Config{}, stdout);
    return 0;
  }
  const char* config_path = cli.text("config", nullptr);
  if (config_path == nullptr) {
    std::fprintf(stderr, "socnav_fw: --config FILE is required (see --print-config)\n");
    return kExitConfig;
  }
  std::uint64_t max_cycles = 0;
  if (!cli.number("cycles", 0, 1, UINT64_MAX, max_cycles)) return kExitConfig;

  auto loaded = fw::load_config_file(config_path);
  if (!loaded) {
    std::fprintf(stderr, "socnav_fw: %s\n", loaded.error().message.c_str());
    return kExitConfig;
  }
  const fw::Config& config = loaded.value();
  const fw::DeviceConfig& devices = config.devices;

  if (uses_sim(devices) && !all_sim(devices)) {
    std::fprintf(stderr,
                 "socnav_fw: %s: the simulated devices come as one world: set lidar and base "
                 "(and camera, or none) to sim together\n",
                 config_path);
    return kExitConfig;
  }
  if (report_unavailable(devices) > 0) {
    std::fprintf(stderr, "socnav_fw: not starting: the robot does not move without its devices\n");
    return kExitDevice;
  }

  // Only the simulated world is available so far: run the loop against it in real time.
  auto scenario = sim::make_scenario(config.sim.scenario.view(), 1);
  if (!scenario) {
    std::fprintf(stderr, "socnav_fw: %s\n", scenario.error().message.c_str());
    return kExitConfig;
  }
  if (auto status = g_world.load(scenario.value(), fw::world_settings(config), 1); !status) {
    std::fprintf(stderr, "socnav_fw: %s\n", status.error().message.c_str());
    return kExitDevice;
  }
  fw::RobotIo io{&g_world.lidar(), devices.camera_driver == "sim" ? &g_world.camera() : nullptr,
                 &g_world.base(), &g_world.clock(), &g_timing_clock};
  static fw::Firmware firmware(io);
  if (auto status = firmware.init(config); !status) {
    std::fprintf(stderr, "socnav_fw: %s\n", status.error().message.c_str());
    return kExitConfig;
  }

  // Last of the set-up: from here on nothing else may take the loop's CPU or page its memory.
  if (config.loop.realtime_priority > 0) {
    // The planner spends the cycle up to loop.plan_margin_us before its end, and the control and
    // report stages run in that margin: it is the only idle time of the loop. If it is less than
    // what the kernel keeps back from real-time threads, the loop is held off the CPU for tens of
    // milliseconds once a second.
    const double share = hal::realtime_runtime_share();
    const double idle_share = static_cast<double>(config.loop.plan_margin_us) / config.loop.period_us;
    if (share > 0.0 && share < 1.0 && idle_share <= 1.0 - share) {
      std::fprintf(stderr,
                   "socnav_fw: not starting: under SCHED_FIFO the kernel holds real-time threads off the "
                   "CPU once they have run %.1f %% of a second (kernel.sched_rt_runtime_us), and "
                   "loop.plan_margin_us = %u leaves only %.1f %% of each cycle idle: raise it above "
                   "%.0f us, or set kernel.sched_rt_runtime_us to -1\n",
                   100.0 * share, config.loop.plan_margin_us, 100.0 * idle_share,
                   (1.0 - share) * config.loop.period_us);
      return kExitConfig;
    }
    if (auto status = hal::enter_realtime(static_cast<int>(config.loop.realtime_priority)); !status) {
      std::fprintf(stderr, "socnav_fw: not starting: loop.realtime_priority: %s\n", status.error().message.c_str());
      return kExitConfig;
    }
    std::printf("socnav_fw: SCHED_FIFO at priority %u, memory locked\n", config.loop.realtime_priority);
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("socnav_fw: running on the simulated world '%s' at %u us per cycle%s\n",
              config.sim.scenario.c_str(), config.loop.period_us,
              max_cycles ? "" : " (Ctrl-C stops)");
  const hal::TimeNs period_ns = hal::us_to_ns(config.loop.period_us);
  fw::RealTimePacer pacer(g_timing_clock, period_ns);
  for (std::uint64_t cycle = 0; !g_stop_requested && (max_cycles == 0 || cycle < max_cycles);
       ++cycle) {
    const hal::TimeNs scheduled = pacer.wait_for_next_cycle();
    firmware.run_cycle(scheduled);
    g_world.step(period_ns);
  }
  (void)g_world.base().stop(g_world.clock().now_ns());

  const fw::PlannerReport planner = firmware.planner_report();
  fw::print_timing_report(firmware.executive(), stdout, &planner);
  if (const char* json_path = cli.text("json", nullptr)) {
    fw::ReportContents report;
    report.program = "socnav_fw";
    report.firmware = &firmware;
    report.host_stub = true;  // only the simulated devices run so far
    if (auto status = fw::write_report_file(json_path, report); !status) {
      std::fprintf(stderr, "socnav_fw: %s\n", status.error().message.c_str());
      return 1;
    }
  }
  return 0;
}
