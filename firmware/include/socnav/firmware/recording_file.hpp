#pragma once
// The flight recording as a file (format: recording_format.hpp). Writing copies the recorder's
// ring and the firmware's configuration and map into one buffer and replaces the file at once
// (a temporary and a rename): never from inside a cycle, since it allocates and does I/O. The
// reader takes a file apart, checks every length against what holds it, and says what is wrong
// with a broken one.
#include <cstdint>
#include <span>
#include <vector>

#include "socnav/firmware/config.hpp"
#include "socnav/firmware/recording_format.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::firmware {

class Firmware;
class FlightRecorder;

// The recording of `firmware`'s current run, written to `path` (mode 0600: the configuration
// holds the command channel's secret). It allocates: outside the cycle.
hal::Status write_recording(const char* path, const Firmware& firmware);

// The same in parts, for a writer on its own thread (recording_writer.hpp): what the header says
// of the ring, taken with a copy of its frames; the part that stays the same through a run (the
// configuration, the map, the devices), encoded once; and the file written from them without
// the heap.
struct RingState {
  std::uint32_t flags = 0;  // RecordingFlag
  std::uint64_t frames_dropped = 0;
  std::uint64_t unframed_events = 0;
  std::uint32_t frames = 0;
};
RingState ring_state(const FlightRecorder& recorder);
std::vector<std::uint8_t> encode_run_description(const Firmware& firmware);
hal::Status write_recording_file(const char* path, const RingState& ring,
                                 std::span<const std::uint8_t> description,
                                 std::span<const std::uint8_t> frames);

struct RecordedMap {
  std::uint32_t width = 0;  // 0: the firmware had no map
  std::uint32_t height = 0;
  double resolution_m = 0.0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<std::uint8_t> states;  // planner::PixelState values, row 0 at the bottom
};

struct RecordedFrame {
  FrameKind kind = FrameKind::kCycle;
  std::uint8_t flags = 0;
  std::span<const std::uint8_t> payload;  // into Recording::bytes
};

struct Recording {
  std::uint32_t flags = 0;  // RecordingFlag
  std::uint64_t frames_dropped = 0;
  std::uint64_t unframed_events = 0;
  Config config;
  RecordedMap map;
  std::uint8_t devices = 0;  // DeviceBit
  bool command_loopback_only = true;
  hal::CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> bytes;  // the whole file
  std::vector<RecordedFrame> frames;
};

// Reads and checks `path` into `out`.
hal::Status read_recording(const char* path, Recording& out);
// The same from bytes already in memory (`out.bytes` takes them).
hal::Status parse_recording(std::vector<std::uint8_t> bytes, Recording& out);

}  // namespace socnav::firmware
