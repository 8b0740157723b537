// libFuzzer target: a flight recording file, as socnav_replay reads it. Invariants: a recording
// that parses has every frame inside the file and a map of width x height pixels; walking a frame's
// events (as socnav_replay --list does) ends at the frame's end or says what is malformed, and a
// scan read never holds more beams than a scan does.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recording_file.hpp"

namespace fw = socnav::firmware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fw::Recording recording;
  if (!fw::parse_recording(std::vector<std::uint8_t>(data, data + size), recording)) return 0;
  const fw::RecordedMap& map = recording.map;
  if (map.states.size() != std::size_t{map.width} * map.height) std::abort();
  static socnav::hal::LidarScan scan;
  for (const fw::RecordedFrame& frame : recording.frames) {
    const std::uint8_t* begin = recording.bytes.data();
    if (frame.payload.data() < begin ||
        frame.payload.data() + frame.payload.size() > begin + recording.bytes.size()) {
      std::abort();
    }
    fw::ByteReader in(frame.payload);
    if (frame.kind == fw::FrameKind::kCycle) {
      (void)in.u64();
      (void)in.i64();
    }
    fw::ClockSteps clocks;
    fw::RecordedEvent event;
    const char* what = nullptr;
    while (in.ok() && in.remaining() > 0) {
      if (!fw::read_event(in, clocks, event, scan, what)) {
        if (what == nullptr) std::abort();  // a refusal says why
        break;
      }
      if (scan.beam_count > socnav::hal::LidarScan::kMaxBeams) std::abort();
    }
  }
  return 0;
}
