#include "socnav/firmware/recorded_event.hpp"

#include "socnav/firmware/recorded_values.hpp"

namespace socnav::firmware {

const char* to_string(EventTag tag) {
  switch (tag) {
    case EventTag::kWorldClock:
      return "a world clock reading";
    case EventTag::kTimingClock:
      return "a timing clock reading";
    case EventTag::kLidarRead:
      return "a lidar scan read";
    case EventTag::kLidarHealth:
      return "the lidar's health";
    case EventTag::kCameraRead:
      return "a camera frame read";
    case EventTag::kCameraHealth:
      return "the camera's health";
    case EventTag::kPeopleRead:
      return "a camera people read";
    case EventTag::kPeopleHealth:
      return "the people detector's health";
    case EventTag::kBaseRead:
      return "an odometry read";
    case EventTag::kBaseHealth:
      return "the base's health";
    case EventTag::kBaseCommand:
      return "a base command";
    case EventTag::kBaseStop:
      return "a base stop";
    case EventTag::kLinkReceive:
      return "a command link receive";
    case EventTag::kLinkSend:
      return "a command link send";
    case EventTag::kDecision:
      return "the cycle's decision";
  }
  return "an unknown event";
}

bool read_event(ByteReader& in, ClockSteps& clocks, RecordedEvent& e, hal::LidarScan& scan,
                const char*& what) {
  const std::uint8_t tag = in.u8();
  e.tag = static_cast<EventTag>(tag);
  what = nullptr;
  constexpr auto kNew = static_cast<std::uint8_t>(hal::ReadResult::kNew);
  switch (e.tag) {
    case EventTag::kWorldClock:
    case EventTag::kTimingClock: {
      hal::TimeNs& last = clocks.of(e.tag);
      // A step is a difference of two readings: one that carries the clock past its range is
      // no recording's.
      if (__builtin_add_overflow(last, in.varint(), &last)) {
        what = "a clock step past the clock's range";
      }
      e.time_ns = last;
      break;
    }
    case EventTag::kLidarHealth:
    case EventTag::kCameraHealth:
    case EventTag::kPeopleHealth:
    case EventTag::kBaseHealth:
      e.health = decode_health(in);
      break;
    case EventTag::kLidarRead:
      e.result = in.u8();
      if (e.result == kNew && !decode(in, scan)) what = "a scan with more beams than a scan holds";
      break;
    case EventTag::kCameraRead: {
      e.result = in.u8();
      if (e.result == kNew) {
        e.frame_stamp_ns = in.i64();
        e.frame_sequence = in.u32();
        e.frame_intrinsics = decode_intrinsics(in);
      }
      break;
    }
    case EventTag::kPeopleRead:
      e.result = in.u8();
      if (e.result == kNew && !decode(in, e.people)) what = "more people than a list holds";
      break;
    case EventTag::kBaseRead:
      e.result = in.u8();
      if (e.result == kNew) e.odometry = decode_odometry(in);
      break;
    case EventTag::kBaseCommand:
      e.command = decode_command(in);
      e.result = in.u8();
      break;
    case EventTag::kBaseStop:
      e.time_ns = in.i64();
      e.result = in.u8();
      break;
    case EventTag::kLinkReceive:
      e.result = in.u8();
      e.text = {};
      if (e.result != static_cast<std::uint8_t>(hal::LinkReceive::kNone)) {
        e.peer.address = in.u32();
        e.peer.port = in.u16();
        e.text = in.text(in.remaining());
      }
      break;
    case EventTag::kLinkSend:
      e.peer.address = in.u32();
      e.peer.port = in.u16();
      e.sent_size = in.u32();
      e.sent_hash = in.u64();
      e.sent = in.u8() != 0;
      break;
    case EventTag::kDecision:
      e.decision = decode_decision(in);
      break;
    default:
      what = "an event of unknown kind";
      return false;
  }
  if (what == nullptr && !in.ok()) what = "an event cut short";
  return what == nullptr;
}

}  // namespace socnav::firmware
