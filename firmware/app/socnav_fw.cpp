// socnav_fw: the robot program. Reads the configuration, opens the devices it names and the map,
// binds the command channel, and runs the loop in real time until SIGINT or SIGTERM (or for
// --cycles cycles). Then it stops the base, closes the devices and writes its report. A device
// that cannot be opened is named, and the program exits non-zero without moving anything.
// It links no simulator code: the simulated world runs under socnav_sim --realtime.
#include <sys/stat.h>

#include <cerrno>
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include "camera_finders.hpp"
#include "cli.hpp"
#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"
#include "socnav/drivers/udp/udp_command_link.hpp"
#if SOCNAV_HAS_XTION
#include "socnav/drivers/xtion/xtion_camera.hpp"
#endif
#include "socnav/firmware/base_link_config.hpp"
#include "socnav/firmware/base_report.hpp"
#include "socnav/firmware/config_file.hpp"
#include "socnav/firmware/dry_run_base.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/memory_report.hpp"
#include "socnav/firmware/pacer.hpp"
#include "socnav/firmware/realtime_start.hpp"
#include "socnav/firmware/recording_triggers.hpp"
#include "socnav/firmware/recording_writer.hpp"
#include "socnav/firmware/report_file.hpp"
#include "socnav/firmware/timing_report.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;
namespace drivers = socnav::drivers;

constexpr int kExitConfig = 2;
constexpr int kExitDevice = 3;

constexpr CliOption kOptions[] = {
    {"config", "FILE", "configuration file (YAML); required"},
    {"print-config", nullptr, "print the default configuration with its documentation and exit"},
    {"cycles", "N", "stop after N cycles (default: run until SIGINT or SIGTERM)"},
    {"json", "FILE", "write the timing, memory and command report to FILE on exit"},
};

volatile std::sig_atomic_t g_stop_requested = 0;
void request_stop(int) {
  g_stop_requested = 1;
}

// Static storage: the firmware holds a camera frame and the planner's grids.
hal::MonotonicClock g_clock;
drivers::hokuyo::HokuyoLidar g_lidar;
drivers::udp::UdpCommandLink g_command_link;
fw::DryRunBase g_dry_run_base(g_clock);
drivers::base::CanPort g_can;
drivers::base::CanopenBase g_canopen_base(g_clock);
// The devices socnav_fw runs with: the Hokuyo lidar, the Xtion when built with OpenNI2 (or no
// camera), and the CANopen base (or the dry-run base, which moves nothing). The command link is
// dropped at start-up when the configuration turns it off; the camera and the CANopen base are
// set at start-up when configured.
fw::RobotIo g_io{&g_lidar, nullptr, nullptr, &g_dry_run_base, &g_clock, &g_clock, &g_command_link};
// Made before the firmware, so that they outlive the camera worker that uses them.
socnav::app::CameraFinders g_finders;
fw::Firmware g_firmware(g_io);
#if SOCNAV_HAS_XTION
std::unique_ptr<drivers::xtion::XtionCamera> g_camera;  // opened once at start-up

// Opens the configured OpenNI2 device (or .oni recording) and hands it to the loop.
bool start_camera(const fw::DeviceConfig& d) {
  drivers::xtion::XtionConfig config;
  config.uri = d.camera_uri.c_str();
  auto camera = drivers::xtion::XtionCamera::open(config, g_clock);
  if (!camera) {
    std::fprintf(stderr, "socnav_fw: camera: driver 'openni2' (device '%s'): %s\n",
                 d.camera_uri.empty() ? "first found" : d.camera_uri.c_str(),
                 camera.error().message.c_str());
    return false;
  }
  g_camera = std::move(camera.value());
  g_io.camera = g_camera.get();
  return true;
}
#endif

// Connects to the configured lidar and waits (bounded: start-up, not the loop) until it streams.
bool start_lidar(const fw::DeviceConfig& d) {
  drivers::hokuyo::HokuyoConfig config;
  config.address = d.lidar_host.view();
  config.port = static_cast<std::uint16_t>(d.lidar_port);
  if (auto s = g_lidar.init(config, g_clock); !s) {
    std::fprintf(stderr, "socnav_fw: lidar: driver 'hokuyo_scip': %s\n", s.error().message.c_str());
    return false;
  }
  const hal::TimeNs give_up = g_clock.now_ns() + 3 * hal::kNsPerS;
  while (!g_lidar.streaming() && g_clock.now_ns() < give_up) {
    g_lidar.service();
    if (g_lidar.phase() == drivers::hokuyo::HokuyoLidar::Phase::kPaused) break;  // it failed
    hal::sleep_until_monotonic_ns(g_clock.now_ns() + hal::kNsPerMs);
  }
  if (g_lidar.streaming()) return true;
  const std::string_view problem = g_lidar.last_error().empty() ? "no reply" : g_lidar.last_error();
  std::fprintf(stderr, "socnav_fw: lidar: driver 'hokuyo_scip' at %s:%u does not stream: %.*s\n",
               d.lidar_host.c_str(), d.lidar_port, static_cast<int>(problem.size()),
               problem.data());
  g_lidar.shutdown();
  return false;
}

// Opens the configured CAN interface and brings the three drives up to operation enabled
// (bounded by the bring-up's own timeouts: start-up, not the loop); the loop then drives them.
bool start_base(const fw::Config& config) {
  const fw::DeviceConfig& d = config.devices;
  if (d.base_driver != fw::BaseDriver::kCanopen) return true;
  const drivers::base::CanopenBaseConfig base = fw::canopen_base_config(config);
  // Only the drives' own frames reach the port: TPDOs, SDO replies, heartbeats and EMCYs.
  std::uint32_t ids[drivers::base::kJointCount * 5];
  std::size_t n = 0;
  for (std::uint8_t node : base.nodes) {
    for (std::uint32_t cob :
         {drivers::base::kTpdo1Base, drivers::base::kTpdo2Base, drivers::base::kSdoReplyBase,
          drivers::base::kHeartbeatBase, drivers::base::kEmcyBase})
      ids[n++] = cob + node;
  }
  if (auto opened = g_can.open_socketcan(d.base_can_interface.view(), {ids, n}); !opened) {
    std::fprintf(stderr, "socnav_fw: base: driver 'canopen' on %s: %s\n",
                 d.base_can_interface.c_str(), opened.error().message.c_str());
    return false;
  }
  hal::Status up = g_canopen_base.open(g_can, base);
  if (up) up = g_canopen_base.bring_up();
  if (!up) {
    std::fprintf(stderr, "socnav_fw: base: driver 'canopen' on %s (nodes %u, %u, %u): %s\n",
                 d.base_can_interface.c_str(), base.nodes[0], base.nodes[1], base.nodes[2],
                 up.error().message.c_str());
    g_can.close();
    return false;
  }
  g_io.base = &g_canopen_base;
  return true;
}

// Says which configured devices this build cannot run with. Returns how many.
int report_unavailable(const fw::DeviceConfig& d) {
  int missing = 0;
  if (d.camera_driver == fw::CameraDriver::kOpenNi2 && !SOCNAV_HAS_XTION) {
    std::fprintf(stderr,
                 "socnav_fw: camera: driver 'openni2' (device '%s') is not available in this "
                 "build; set devices.camera.driver to none to track people by laser alone\n",
                 d.camera_uri.empty() ? "first found" : d.camera_uri.c_str());
    ++missing;
  }
  return missing;
}

// A file the configuration names (the map, the face model): as given, or beside the configuration
// file when relative.
fw::ConfigText beside_config(const char* config_path, const fw::ConfigText& file) {
  fw::ConfigText path;
  const char* slash = std::strrchr(config_path, '/');
  if (file.view().front() == '/' || slash == nullptr) {
    path = file;
  } else {
    path.format("%.*s/%s", static_cast<int>(slash - config_path), config_path, file.c_str());
  }
  return path;
}

// The program's own section of the report: the command channel and the dry run.
class RobotSection final : public fw::ReportSection {
 public:
  void write(fw::JsonWriter& json) const override {
    fw::write_command_counters(g_firmware.command_channel().counters(), json);
    const bool canopen = g_io.base == &g_canopen_base;
    fw::begin_base_block(json, fw::name_of(g_firmware.config().devices.base_driver),
                         canopen ? &g_canopen_base : nullptr);
    json.value("driver", fw::name_of(g_firmware.config().devices.base_driver));
    if (!canopen) {
      json.value("commands", g_dry_run_base.commands());
      json.value("moving_commands", g_dry_run_base.moving_commands());
      json.value("stops", g_dry_run_base.stops());
    }
    json.end_object();
    json.begin_object("lidar");
    json.value("scans", g_lidar.counters().scans);
    json.value("scans_used", g_firmware.snapshot().scans_received);
    json.value("missed_scans", g_lidar.counters().missed_scans);
    json.end_object();
    json.value("goal_state", socnav::planner::to_string(
                                 socnav::planner::goal_state(g_firmware.navigation().state())));
  }
};

// The flight recording's files: <recorder.directory>/socnav-<cycle>-<why>.rec, handed to the
// writer thread between cycles.
fw::RecordingWriter g_recording_writer;
fw::RecordingTriggers g_recording_triggers;

bool hand_over_recording(const fw::Config& config, const char* why) {
  hal::FixedString<1024> path;
  path.format("%s/socnav-%06" PRIu64 "-%s.rec", config.recorder.directory.c_str(),
              g_firmware.executive().loop_stats().cycles, why);
  if (!g_recording_writer.submit(path.c_str())) return false;
  std::printf("socnav_fw: flight recording to %s\n", path.c_str());
  return true;
}

// The dry run's log: each change of command, printed between cycles.
void print_dry_run_log() {
  hal::VelocityCommand cmd;
  while (g_dry_run_base.take_logged(cmd)) {
    std::printf("socnav_fw: dry run: t=%.2f s vx=%.3f m/s vy=%.3f m/s wz=%.3f rad/s\n",
                hal::ns_to_s(cmd.stamp_ns), static_cast<double>(cmd.vx_mps),
                static_cast<double>(cmd.vy_mps), static_cast<double>(cmd.wz_radps));
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("socnav_fw",
          "The socnav robot firmware: runs the control loop on the configured devices.", kOptions);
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
  if (devices.lidar_driver == fw::LidarDriver::kSim ||
      devices.camera_driver == fw::CameraDriver::kSim ||
      devices.base_driver == fw::BaseDriver::kSim) {
    std::fprintf(stderr,
                 "socnav_fw: %s: the simulated devices run under socnav_sim --realtime (with "
                 "--command HOST:PORT for the command channel); socnav_fw drives real ones\n",
                 config_path);
    return kExitConfig;
  }
  if (config.map.yaml.empty()) {
    std::fprintf(stderr, "socnav_fw: %s: map.yaml: the robot needs a map to navigate on\n",
                 config_path);
    return kExitConfig;
  }
  // The camera path's finders, before any device is touched: a model that will not load is a
  // configuration error. Their files, like the map, may be given beside the configuration.
  fw::PerceptionConfig perception = config.perception;
  for (fw::ConfigText* file :
       {&perception.face_model, &perception.yolo_model, &perception.yolo_weights}) {
    if (!file->empty()) *file = beside_config(config_path, *file);
  }
  auto finders = socnav::app::make_camera_finders(perception);
  if (!finders) {
    std::fprintf(stderr, "socnav_fw: %s\n", finders.error().message.c_str());
    return kExitConfig;
  }
  g_finders = std::move(finders.value());
  g_io.face_finder = g_finders.faces.get();
  g_io.image_people = g_finders.people.get();
  // cv::dnn and HOG allocate, and take milliseconds a head or tens a slice: off the loop's thread.
  g_io.camera_work_on_thread = true;
  int unavailable = report_unavailable(devices);
#if SOCNAV_HAS_XTION
  if (devices.camera_driver == fw::CameraDriver::kOpenNi2 && !start_camera(devices)) {
    ++unavailable;
  }
#endif
  if (unavailable > 0) {
    std::fprintf(stderr, "socnav_fw: not starting: the robot does not move without its devices\n");
    return kExitDevice;
  }

  g_io.command = nullptr;
  if (config.command.port != 0) {
    if (auto opened = g_command_link.open(config.command.address.view(),
                                          static_cast<std::uint16_t>(config.command.port));
        !opened) {
      std::fprintf(stderr, "socnav_fw: %s\n", opened.error().message.c_str());
      return kExitDevice;
    }
    g_io.command = &g_command_link;
  }
  if (auto status = g_firmware.init(config); !status) {
    std::fprintf(stderr, "socnav_fw: %s\n", status.error().message.c_str());
    return kExitConfig;
  }
  const bool recording_files = !config.recorder.directory.empty();
  if (recording_files) {
    struct stat st {};
    if (config.recorder.seconds == 0 || ::stat(config.recorder.directory.c_str(), &st) != 0 ||
        !S_ISDIR(st.st_mode)) {
      std::fprintf(stderr, "socnav_fw: recorder.directory: %s: %s\n",
                   config.recorder.directory.c_str(),
                   config.recorder.seconds == 0 ? "the recorder is off (recorder.seconds: 0)"
                                                : "not a directory");
      return kExitConfig;
    }
  }
  const fw::ConfigText map = beside_config(config_path, config.map.yaml);
  auto map_loaded = g_firmware.navigation().load_map_file(map.c_str());
  if (!map_loaded) {
    std::fprintf(stderr, "socnav_fw: map.yaml: %s\n", map_loaded.error().message.c_str());
    return kExitConfig;
  }
  std::printf("socnav_fw: map %s\n", socnav::planner::describe_map(map_loaded.value()).c_str());
  if (auto prepared = g_firmware.map_changed(); !prepared) {
    std::fprintf(stderr, "socnav_fw: localisation: %s\n", prepared.error().message.c_str());
    return kExitConfig;
  }
  if (auto free =
          g_firmware.navigation().check_free(config.map.initial_x_m, config.map.initial_y_m);
      !free) {
    std::fprintf(stderr, "socnav_fw: map.initial_pose: %s\n", free.error().message.c_str());
    return kExitConfig;
  }
  if (recording_files) {
    // After the map: a recording holds it. The writer's thread keeps the ordinary priority.
    if (auto started = g_recording_writer.start(g_firmware); !started) {
      std::fprintf(stderr, "socnav_fw: %s\n", started.error().message.c_str());
      return kExitConfig;
    }
    g_recording_triggers.configure(config.recorder);
  }
  // The base first: a bus or a drive that is not there is said before the lidar is woken.
  if (!start_base(config) || !start_lidar(devices)) {
    std::fprintf(stderr, "socnav_fw: not starting: the robot does not move without its devices\n");
    return kExitDevice;
  }
  // Last of the set-up: from here on nothing else may take the loop's CPU or page its memory.
  // Only this thread becomes real-time: the Xtion's reader and the camera worker, started above,
  // keep the ordinary priority beneath it.
  if (!fw::enter_realtime_if_asked("socnav_fw", config)) {
    (void)g_io.base->stop(g_clock.now_ns());
    g_lidar.shutdown();
    return kExitConfig;
  }

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf(
      "socnav_fw: running at %u us per cycle on %s; lidar %s:%u, camera %s, base %s; "
      "commands on %s:%u; pose: %s%s\n",
      config.loop.period_us, map.c_str(), devices.lidar_host.c_str(), devices.lidar_port,
      fw::name_of(devices.camera_driver).data(), fw::name_of(devices.base_driver).data(),
      config.command.port != 0 ? config.command.address.c_str() : "(none)", g_command_link.port(),
      config.localisation.enabled
          ? "Monte Carlo localisation on the map, from the configured initial pose"
          : "odometry from the configured initial pose (localisation off)",
      max_cycles ? "" : " (SIGINT or SIGTERM stops)");
  std::fflush(stdout);
  fw::RealTimePacer pacer(g_clock, hal::us_to_ns(config.loop.period_us));
  for (std::uint64_t cycle = 0; !g_stop_requested && (max_cycles == 0 || cycle < max_cycles);
       ++cycle) {
    const hal::TimeNs scheduled = pacer.wait_for_next_cycle();
    g_firmware.run_cycle(scheduled);
    print_dry_run_log();
    hal::FixedString<64> why;
    if (recording_files &&
        g_recording_triggers.after_cycle(g_firmware.supervisor().active_mask(),
                                         g_firmware.operator_commands().record_requests(),
                                         g_clock.now_ns(), why) &&
        hand_over_recording(config, why.c_str())) {
      g_recording_triggers.written(g_clock.now_ns(), why.view().starts_with("stop"));
    }
  }
  (void)g_io.base->stop(g_clock.now_ns());
  print_dry_run_log();
  g_lidar.shutdown();
#if SOCNAV_HAS_XTION
  if (g_camera) g_camera->close();
#endif
  g_command_link.close();
  std::printf("socnav_fw: stopped%s; the base commanded to stop\n",
              g_stop_requested ? " by signal" : "");
  if (recording_files) {
    g_recording_writer.wait_idle();  // a file from a late stop first
    (void)hand_over_recording(config, "exit");
    g_recording_writer.stop();
    std::printf("socnav_fw: %" PRIu64 " flight recording(s) written, %" PRIu64 " failed, %" PRIu64
                " not written (busy, too soon or past max_files)\n",
                g_recording_writer.written(), g_recording_writer.failed(),
                g_recording_writer.refused_busy() + g_recording_triggers.skipped());
    if (g_recording_writer.failed() > 0) {
      std::fprintf(stderr, "socnav_fw: flight recording: %s\n",
                   g_recording_writer.last_error().c_str());
    }
  }

  const fw::PlannerReport planner = g_firmware.planner_report();
  const fw::GazeReport gaze = g_firmware.gaze_report();
  const fw::BaseIoReport base_io = g_firmware.base_io_report();
  fw::print_timing_report(g_firmware.executive(), stdout, &planner, &gaze, &base_io);
  fw::print_memory_report(fw::memory_figures(g_firmware), stdout);
  if (const char* json_path = cli.text("json", nullptr)) {
    const RobotSection section;
    fw::ReportContents report;
    report.program = "socnav_fw";
    report.firmware = &g_firmware;
    report.section = &section;
    if (auto status = fw::write_report_file(json_path, report); !status) {
      std::fprintf(stderr, "socnav_fw: %s\n", status.error().message.c_str());
      return 1;
    }
  }
  return 0;
}
