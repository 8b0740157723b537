// libFuzzer target: bytes from the lidar's socket through the SCIP 2.0 framer, the reply parser,
// the scan decoder and the sensor-information parsers. Invariant: a decoded scan has exactly the
// step count its echo asked for, within the decoder's capacity.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_reply.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/sensor_info.hpp"

namespace hokuyo = socnav::drivers::hokuyo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hokuyo::ReplyFramer framer;  // large: static, as in the driver
  framer = hokuyo::ReplyFramer{};
  framer.append({reinterpret_cast<const char*>(data), size});
  std::string_view block;
  while (framer.next(block)) {
    hokuyo::ScipReply reply;
    if (hokuyo::parse_reply(block, reply) != hokuyo::ReplyParse::kOk) continue;
    hokuyo::ScanEcho echo;
    if (hokuyo::parse_scan_echo(reply.echo, echo)) {
      static hokuyo::DecodedScan scan;
      std::uint32_t bad = 0;
      if (hokuyo::decode_scan(reply, echo.request, scan, bad) == hokuyo::ScanDecode::kOk) {
        if (scan.count != echo.request.value_count()) std::abort();
        if (scan.count > hokuyo::DecodedScan::kMaxValues) std::abort();
      }
    }
    hokuyo::SensorParameters params;
    hokuyo::SensorVersion version;
    hokuyo::SensorState state;
    (void)hokuyo::parse_parameters(reply, params);
    (void)hokuyo::parse_version(reply, version);
    (void)hokuyo::parse_state(reply, state);
  }
  return 0;
}
