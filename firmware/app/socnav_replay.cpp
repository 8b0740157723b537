// socnav_replay: runs the firmware's own code again on a flight recording (socnav_sim --record,
// or the robot's recorder) and checks, cycle by cycle, that it makes the same device calls, sends
// the same commands and takes the same decisions. Prints `identical` and exits 0 when every cycle
// matches; names the first cycle that differs and exits 1 otherwise; exits 2 when the file cannot
// be read or cannot be replayed (and says why). --list prints what the recording holds instead.
#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "cli.hpp"
#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recording_file.hpp"
#include "socnav/firmware/replay_io.hpp"
#include "socnav/firmware/replayer.hpp"
#include "socnav/planner/navigation.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace fw = socnav::firmware;
namespace hal = socnav::hal;

constexpr int kExitDiffers = 1;
constexpr int kExitUnusable = 2;

constexpr CliOption kOptions[] = {
    {"list", nullptr, "print the recording's header and one line a cycle instead of replaying"},
};

// One line a frame: the world time, the scan, the odometry, the command, the decision.
void list(const fw::Recording& r) {
  std::printf("flight recording v%u: %zu frames, %" PRIu64 " dropped by the ring, %s%s\n",
              fw::kRecordingVersion, r.frames.size(), r.frames_dropped,
              (r.flags & fw::kStartsAtRun) != 0 ? "from its run's start" : "run start overwritten",
              (r.flags & fw::kHasTruncatedFrame) != 0 ? ", a frame truncated" : "");
  std::printf("map %ux%u at %.3f m, period %u us, social planner %s\n", r.map.width, r.map.height,
              r.map.resolution_m, r.config.loop.period_us, r.config.planner.social ? "on" : "off");
  std::printf("%8s %10s %6s %5s %9s %9s %8s %8s %-7s %6s %6s %7s %s\n", "cycle", "world_s", "scan",
              "beams", "odom_x", "odom_y", "cmd_vx", "cmd_wz", "action", "trials", "clocks",
              "bytes", "stops");
  static hal::LidarScan scan;
  for (const fw::RecordedFrame& frame : r.frames) {
    fw::ByteReader in(frame.payload);
    if (frame.kind == fw::FrameKind::kRunStart) {
      const double x = in.f64(), y = in.f64(), yaw = in.f64();
      std::printf("run start at (%.3f, %.3f, %.3f rad)\n", x, y, yaw);
      continue;
    }
    const std::uint64_t cycle = in.u64();
    (void)in.i64();
    double world_s = -1.0, odom_x = 0.0, odom_y = 0.0;
    long scan_sequence = -1;
    std::uint32_t beams = 0, clock_readings = 0;
    float vx = 0.0f, wz = 0.0f;
    fw::CycleDecision decision;
    bool decided = false;
    fw::RecordedEvent e;
    fw::ClockSteps clocks;
    const char* what = nullptr;
    while (in.remaining() > 0) {
      if (!fw::read_event(in, clocks, e, scan, what)) {
        std::printf("%8" PRIu64 " malformed: %s\n", cycle, what);
        break;
      }
      const bool fresh = e.result == static_cast<std::uint8_t>(hal::ReadResult::kNew);
      switch (e.tag) {
        case fw::EventTag::kWorldClock:
          if (world_s < 0.0) world_s = hal::ns_to_s(e.time_ns);
          break;
        case fw::EventTag::kTimingClock:
          ++clock_readings;
          break;
        case fw::EventTag::kLidarRead:
          if (fresh) {
            scan_sequence = scan.sequence;
            beams = scan.beam_count;
          }
          break;
        case fw::EventTag::kBaseRead:
          if (fresh) {
            odom_x = e.odometry.x_m;
            odom_y = e.odometry.y_m;
          }
          break;
        case fw::EventTag::kBaseCommand:
          vx = e.command.vx_mps;
          wz = e.command.wz_radps;
          break;
        case fw::EventTag::kDecision:
          decision = e.decision;
          decided = true;
          break;
        default:
          break;
      }
    }
    const char* action = !decided || decision.action == fw::CycleDecision::kNoAction
                             ? "-"
                             : socnav::planner::to_string(
                                   static_cast<socnav::planner::SocialAction>(decision.action));
    std::printf("%8" PRIu64 " %10.3f %6ld %5u %9.3f %9.3f %8.3f %8.3f %-7s %6u %6u %7zu 0x%x%s\n",
                cycle, world_s, scan_sequence, beams, odom_x, odom_y, vx, wz, action,
                decision.trials, clock_readings, frame.payload.size(), decision.active_stops,
                (frame.flags & fw::kFrameTruncated) != 0 ? " truncated" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  // The recording is the one argument that is not an option.
  const char* path = nullptr;
  if (argc >= 2 && std::strncmp(argv[1], "--", 2) != 0) {
    path = argv[1];
    argv[1] = argv[0];
    --argc;
    ++argv;
  }
  Cli cli("socnav_replay", "socnav_replay FILE: replays a flight recording bit-exact", kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : kExitUnusable;
  if (path == nullptr) {
    std::fprintf(stderr, "socnav_replay: give the recording: socnav_replay FILE [--list]\n");
    return kExitUnusable;
  }
  static fw::Recording recording;
  if (auto read = fw::read_recording(path, recording); !read) {
    std::fprintf(stderr, "socnav_replay: %s\n", read.error().message.c_str());
    return kExitUnusable;
  }
  if (cli.has("list")) {
    list(recording);
    return 0;
  }
  static fw::ReplayIo io(recording);
  static fw::Firmware firmware(io.io());
  auto outcome = fw::replay(recording, io, firmware);
  if (!outcome) {
    std::fprintf(stderr, "socnav_replay: %s: %s\n", path, outcome.error().message.c_str());
    return kExitUnusable;
  }
  const fw::ReplayOutcome& o = outcome.value();
  if (!o.identical) {
    std::printf("cycle %" PRIu64 " differs: %s (%" PRIu64 " cycles identical before it)\n",
                o.first_difference_cycle, o.difference.c_str(), o.cycles);
    return kExitDiffers;
  }
  std::printf("identical: %" PRIu64 " cycles\n", o.cycles);
  return 0;
}
