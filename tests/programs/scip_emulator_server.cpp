// A SCIP 2.0 sensor on 127.0.0.1:PORT in real time, for the scip_probe check: a UST-20LX looking
// at a round room 3 m in radius, one scan every 25 ms, until its client has come and gone or
// the time limit passes.
//   scip_emulator_server PORT SECONDS
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "socnav/drivers/hokuyo/scip_emulator.hpp"
#include "socnav/hal/clock.hpp"

int main(int argc, char** argv) {
  namespace hal = socnav::hal;
  namespace hk = socnav::drivers::hokuyo;
  if (argc != 3) {
    std::fprintf(stderr, "usage: scip_emulator_server PORT SECONDS\n");
    return 2;
  }
  const auto port = static_cast<std::uint16_t>(std::atoi(argv[1]));
  const double seconds = std::atof(argv[2]);
  hal::MonotonicClock clock;
  auto emulator = std::make_unique<hk::ScipEmulator>();
  if (auto s = emulator->start(hk::EmulatedSensor{}, clock.now_ns(), port); !s) {
    std::fprintf(stderr, "scip_emulator_server: %s\n", s.error().message.c_str());
    return 1;
  }
  auto scan = std::make_unique<hal::LidarScan>();
  scan->beam_count = 1081;
  scan->range_min_m = 0.02f;
  scan->range_max_m = 60.0f;
  for (std::uint32_t i = 0; i < scan->beam_count; ++i) scan->ranges_m[i] = 3.0f;
  const hal::TimeNs start = clock.now_ns();
  const hal::TimeNs end = start + static_cast<hal::TimeNs>(seconds * 1e9);
  hal::TimeNs next_scan = start;
  bool had_client = false;
  while (clock.now_ns() < end) {
    const hal::TimeNs now = clock.now_ns();
    if (now >= next_scan) {
      scan->stamp_ns = next_scan;
      emulator->publish(*scan);
      next_scan += 25 * hal::kNsPerMs;
    }
    emulator->service(now);
    had_client |= emulator->client_connected();
    if (had_client && !emulator->client_connected()) return 0;  // served and gone
    hal::sleep_until_monotonic_ns(now + hal::kNsPerMs);
  }
  return had_client ? 0 : 1;
}
