#pragma once
// One event of a flight recording's frame, decoded: the one reader of the event list that the
// recording taps write (recording_format.hpp). The replay answers the firmware's device calls
// from it, and socnav_replay --list prints it.
#include <cstdint>
#include <string_view>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/cycle_decision.hpp"
#include "socnav/firmware/recording_format.hpp"
#include "socnav/hal/base.hpp"
#include "socnav/hal/command_link.hpp"
#include "socnav/hal/device_health.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/people_detector.hpp"
#include "socnav/hal/rgbd_frame.hpp"

namespace socnav::firmware {

struct RecordedEvent {
  EventTag tag = EventTag::kWorldClock;
  hal::TimeNs time_ns = 0;         // a clock's reading; a stop's stamp
  std::uint8_t result = 0;         // the ReadResult, CommandResult or LinkReceive of the call
  hal::DeviceHealth health;        // a health event
  hal::Odometry odometry;          // an odometry read, when new
  hal::DetectedPeople people;      // a people read, when new
  hal::TimeNs frame_stamp_ns = 0;  // a camera frame read, when new
  std::uint32_t frame_sequence = 0;
  hal::CameraIntrinsics frame_intrinsics;
  hal::VelocityCommand command;  // a base command
  hal::LinkPeer peer;            // a receive's sender, a send's addressee
  std::string_view text;         // a received line (into the recording)
  std::uint32_t sent_size = 0;   // a sent message's length, digest and whether the link took it
  std::uint64_t sent_hash = 0;
  bool sent = false;
  CycleDecision decision;
};

// The clocks' last readings in the frame being read: each reading is stored as its step from the
// one before (a search reads the timing clock thousands of times a cycle; each step takes one to
// three bytes). A frame starts from zero.
struct ClockSteps {
  hal::TimeNs world_ns = 0;
  hal::TimeNs timing_ns = 0;
  hal::TimeNs& of(EventTag clock) { return clock == EventTag::kWorldClock ? world_ns : timing_ns; }
};

// Reads the next event; a scan read's scan goes to `scan` (large: the caller's storage). False,
// with `what` saying why, when the event is cut short or malformed.
bool read_event(ByteReader& in, ClockSteps& clocks, RecordedEvent& event, hal::LidarScan& scan,
                const char*& what);

// A name for an event tag, for the messages.
const char* to_string(EventTag tag);

}  // namespace socnav::firmware
