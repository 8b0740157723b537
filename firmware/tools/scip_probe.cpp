// scip_probe: checks a Hokuyo SCIP 2.0 sensor the way its user would before trusting it. It
// connects, prints what VV, PP and II report, streams N scans and reports their rate, the sensor
// clock's mapping and every error; exit 0 when all N scans came clean. With --replay it decodes a
// file of captured sensor bytes instead, reply by reply.
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <string_view>

#include "cli.hpp"
#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"
#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/sensor_info.hpp"
#include "socnav/hal/clock.hpp"

namespace {

using socnav::app::Cli;
using socnav::app::CliOption;
namespace hal = socnav::hal;
namespace hk = socnav::drivers::hokuyo;

constexpr CliOption kOptions[] = {
    {"host", "ADDRESS", "sensor address (default 192.168.0.10)"},
    {"port", "PORT", "sensor port (default 10940)"},
    {"scans", "N", "scans to stream (default 100)"},
    {"timeout-s", "T", "give up after T seconds without the scans (default 10)"},
    {"intensity", nullptr, "stream ME (ranges and intensities) instead of MD"},
    {"replay", "FILE", "decode captured sensor bytes from FILE instead of connecting"},
};

int replay(const char* path) {
  std::FILE* in = std::fopen(path, "rb");
  if (in == nullptr) {
    std::fprintf(stderr, "scip_probe: %s: cannot open\n", path);
    return 2;
  }
  auto framer = std::make_unique<hk::ReplyFramer>();
  auto scan = std::make_unique<hk::DecodedScan>();
  int replies = 0, failures = 0;
  char chunk[4096];
  const auto drain = [&] {
    std::string_view block;
    while (framer->next(block)) {
      ++replies;
      hk::ScipReply reply;
      if (hk::parse_reply(block, reply) != hk::ReplyParse::kOk) {
        std::printf("reply %d: malformed (no status line)\n", replies);
        ++failures;
        continue;
      }
      std::printf("reply %d: %.*s status %.*s (checksum %s)", replies,
                  static_cast<int>(reply.echo.size()), reply.echo.data(),
                  static_cast<int>(reply.status.size()), reply.status.data(),
                  reply.status_checksum_ok ? "ok" : "BAD");
      failures += reply.status_checksum_ok ? 0 : 1;
      hk::ScanEcho echo;
      // SCIP 2.0: a GD/GE reply carries its scan with status 00, streamed MD/ME data with 99.
      const bool single = reply.command() == "GD" || reply.command() == "GE";
      if (hk::parse_scan_echo(reply.echo, echo) && reply.status_is(single ? "00" : "99")) {
        std::uint32_t bad_line = 0;
        const hk::ScanDecode result = hk::decode_scan(reply, echo.request, *scan, bad_line);
        if (result == hk::ScanDecode::kOk) {
          std::printf(", %u values at %u ms, first %u mm", scan->count, scan->timestamp_ms,
                      scan->range_mm[0]);
        } else {
          std::printf(", scan: %s (payload line %u)", hk::to_string(result), bad_line);
          ++failures;
        }
      }
      if (reply.echo_command() == "VV" || reply.echo_command() == "PP" ||
          reply.echo_command() == "II") {
        hk::SensorVersion version;
        hk::SensorParameters parameters;
        hk::SensorState state;
        const hal::Status parsed = reply.command() == "VV" ? hk::parse_version(reply, version)
                                   : reply.command() == "PP"
                                       ? hk::parse_parameters(reply, parameters)
                                       : hk::parse_state(reply, state);
        std::printf(", %s", parsed ? "every line's checksum ok" : parsed.error().message.c_str());
        failures += parsed ? 0 : 1;
      }
      std::printf(", %u payload lines\n", reply.line_count);
    }
  };
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, in)) > 0;) {
    framer->append(std::string_view(chunk, n));
    drain();
  }
  std::fclose(in);
  if (framer->buffered() > 0) {
    // A capture often stops right after the last line: its closing empty line is taken as read.
    std::printf("(end of file closes a reply of %zu bytes)\n", framer->buffered());
    framer->append("\n\n");
    drain();
  }
  std::printf("%d replies, %d with errors\n", replies, failures);
  return failures == 0 && replies > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("scip_probe", "Connects to a SCIP 2.0 lidar, prints its identity and streams scans.",
          kOptions);
  if (!cli.parse(argc, argv)) return cli.help_shown() ? 0 : 2;
  if (const char* path = cli.text("replay", nullptr)) return replay(path);
  std::uint64_t port = 0, scans = 0, timeout_s = 0;
  if (!cli.number("port", 10940, 1, 65535, port) ||
      !cli.number("scans", 100, 1, 10'000'000, scans) ||
      !cli.number("timeout-s", 10, 1, 3600, timeout_s)) {
    return 2;
  }
  hk::HokuyoConfig config;
  config.address = cli.text("host", "192.168.0.10");
  config.port = static_cast<std::uint16_t>(port);
  config.request.with_intensity = cli.has("intensity");
  hal::MonotonicClock clock;
  auto lidar = std::make_unique<hk::HokuyoLidar>();
  if (auto s = lidar->init(config, clock); !s) {
    std::fprintf(stderr, "scip_probe: %s\n", s.error().message.c_str());
    return 2;
  }
  const hal::TimeNs start = clock.now_ns();
  const hal::TimeNs give_up = start + static_cast<hal::TimeNs>(timeout_s) * hal::kNsPerS;
  auto scan = std::make_unique<hal::LidarScan>();
  bool printed_identity = false;
  std::uint64_t received = 0;
  hal::TimeNs first_stamp = 0, last_stamp = 0;
  std::uint32_t first_sequence = 0, last_sequence = 0;
  std::uint64_t rate_scans = 0, connection = 0;
  while (received < scans && clock.now_ns() < give_up) {
    const hal::ReadResult result = lidar->read_latest(*scan);
    if (lidar->counters().connects != connection) {
      // A new connection starts the sensor's stamps and sequence afresh: the rate is measured
      // over the scans of one connection, the last.
      connection = lidar->counters().connects;
      rate_scans = 0;
    }
    if (lidar->streaming() && !printed_identity) {
      printed_identity = true;
      const auto& v = lidar->version();
      const auto& p = lidar->parameters();
      const auto& s = lidar->sensor_state();
      std::printf("VV  vendor '%s' product '%s' firmware '%s' protocol '%s' serial '%s'\n",
                  v.vendor.c_str(), v.product.c_str(), v.firmware.c_str(), v.protocol.c_str(),
                  v.serial.c_str());
      std::printf("PP  model '%s' DMIN %u DMAX %u ARES %u AMIN %u AMAX %u AFRT %u SCAN %u rpm\n",
                  p.model.c_str(), p.min_range_mm, p.max_range_mm, p.resolution, p.first_step,
                  p.last_step, p.front_step, p.scan_rpm);
      std::printf("II  laser '%s' speed '%s' mode '%s' link '%s' status '%s'\n", s.laser.c_str(),
                  s.motor_speed.c_str(), s.measuring_mode.c_str(), s.bit_rate.c_str(),
                  s.status.c_str());
      std::printf("TM  round trip %.3f ms\n", lidar->sensor_clock().round_trip_ns() * 1e-6);
    }
    if (result == hal::ReadResult::kNew) {
      if (rate_scans == 0) {
        first_stamp = scan->stamp_ns;
        first_sequence = scan->sequence;
      }
      last_stamp = scan->stamp_ns;
      last_sequence = scan->sequence;
      ++received;
      ++rate_scans;
    }
    // A tool, not the loop: 1 ms between polls while streaming; during the handshake 20 us, so
    // that the TM round trip is measured to the reply's arrival, not to the next poll.
    const hal::TimeNs poll_ns = lidar->streaming() ? hal::kNsPerMs : 20 * hal::kNsPerUs;
    hal::sleep_until_monotonic_ns(clock.now_ns() + poll_ns);
  }
  const auto& c = lidar->counters();
  std::printf("scans %" PRIu64 " of %" PRIu64 " in %.2f s", received, scans,
              hal::ns_to_s(clock.now_ns() - start));
  if (rate_scans > 1) {
    const double span_s = hal::ns_to_s(last_stamp - first_stamp);
    std::printf(", %.2f Hz by the sensor's stamps (%u sensor periods%s)",
                (last_sequence - first_sequence) / span_s, last_sequence - first_sequence,
                c.connects > 1 ? ", over the last connection" : "");
  }
  std::printf("\nerrors: checksum %" PRIu64 ", malformed %" PRIu64 ", status %" PRIu64
              ", timeouts %" PRIu64 ", missed scans %" PRIu64 ", connections %" PRIu64 "\n",
              c.checksum_errors, c.malformed_frames, c.status_errors, c.timeouts, c.missed_scans,
              c.connects);
  if (!lidar->last_error().empty()) {
    std::printf("last error: %.*s\n", static_cast<int>(lidar->last_error().size()),
                lidar->last_error().data());
  }
  lidar->shutdown();
  // Clean means all N scans over one connection: a reconnection is a lost link, even if the
  // scans came in the end.
  const bool clean = received == scans && c.checksum_errors == 0 && c.malformed_frames == 0 &&
                     c.status_errors == 0 && c.timeouts == 0 && c.connects == 1;
  return clean ? 0 : 1;
}
