#pragma once
// The flight recording's file format, version 1. Every value is little-endian; floating-point
// values are stored as their IEEE 754 bit patterns, so that a replay gets back exactly what the
// loop saw. A reader refuses another version.
//
//   header   magic "SNFLIGHT", u32 version, u32 flags (RecordingFlag),
//            u64 frames dropped (the ring's oldest frames, overwritten), u64 unframed events
//   config   u32 field count, then per field (visit_config order): text path, u8 ConfigValueKind,
//            the value (u32 | f64 | u8 | text | u32 choice index)
//   map      u32 width, u32 height, f64 resolution, f64 origin x, f64 origin y, then width*height
//            PixelState bytes, row 0 at the bottom (width 0: no map)
//   devices  u8 DeviceBit mask, u8 command link loopback-only, camera intrinsics (f32 fx fy cx cy,
//            u16 width height)
//   frames   u32 count, then per frame: u8 FrameKind, u8 frame flags (FrameFlag), u32 payload
//            bytes, the payload
//
// A run-start frame's payload is the initial pose (f64 x, y, yaw) and the events of
// Firmware::begin_run; a cycle frame's is u64 cycle, i64 scheduled start, the cycle's events in
// the order the firmware made the calls, and last a kDecision event. Each event is a u8 EventTag
// and its fields, written by recording_taps.cpp and read back by replay_io.cpp (the two halves
// of one list: a change to one is a change to the other and to kRecordingVersion).
#include <cstdint>

namespace socnav::firmware {

inline constexpr char kRecordingMagic[8] = {'S', 'N', 'F', 'L', 'I', 'G', 'H', 'T'};
inline constexpr std::uint32_t kRecordingVersion = 1;

enum RecordingFlag : std::uint32_t {
  kStartsAtRun = 1u << 0,        // the first frame is its run's start: it can be replayed
  kHasTruncatedFrame = 1u << 1,  // a frame outgrew FlightRecorder::kMaxFrameBytes
};

enum class FrameKind : std::uint8_t { kRunStart = 1, kCycle = 2 };
enum FrameFlag : std::uint8_t { kFrameTruncated = 1u << 0 };

enum DeviceBit : std::uint8_t { kHasCamera = 1u << 0, kHasPeople = 1u << 1, kHasCommand = 1u << 2 };

enum class ConfigValueKind : std::uint8_t { kU32 = 1, kF64 = 2, kBool = 3, kText = 4, kChoice = 5 };

enum class EventTag : std::uint8_t {
  kWorldClock = 1,   // varint: the reading less the frame's previous one of this clock (or 0)
  kTimingClock = 2,  // the same, for the timing clock
  kLidarRead = 3,    // u8 ReadResult; when new: the scan (see recording_taps.cpp)
  kLidarHealth = 4,  // DeviceHealth
  kCameraRead = 5,   // u8 ReadResult; when new: stamp, sequence, intrinsics (never the images)
  kCameraHealth = 6,
  kPeopleRead = 7,  // u8 ReadResult; when new: stamp, count, per person bearing, range, p_gaze
  kPeopleHealth = 8,
  kBaseRead = 9,  // u8 ReadResult; when new: the odometry
  kBaseHealth = 10,
  kBaseCommand = 11,  // the command (vx, vy, wz, stamp) and the u8 CommandResult
  kBaseStop = 12,     // i64 stamp and the u8 CommandResult
  kLinkReceive = 13,  // u8 LinkReceive; when a message: peer (u32, u16) and the text
  kLinkSend = 14,     // peer, u32 length, u64 FNV-1a of the message, u8 accepted
  kDecision = 15,     // CycleDecision (cycle_decision.hpp)
};

}  // namespace socnav::firmware
