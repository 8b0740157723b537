#include "socnav/firmware/replay_io.hpp"

#include <cstring>

#include "socnav/firmware/cycle_decision.hpp"

namespace socnav::firmware {

ReplayIo::ReplayIo(const Recording& recording) : recording_(recording) {
  io_.lidar = &lidar_;
  io_.camera = (recording.devices & kHasCamera) != 0 ? &camera_ : nullptr;
  io_.people = (recording.devices & kHasPeople) != 0 ? &people_ : nullptr;
  io_.command = (recording.devices & kHasCommand) != 0 ? &command_ : nullptr;
  io_.base = &base_;
  io_.world_clock = &world_clock_;
  io_.timing_clock = &timing_clock_;
}

void ReplayIo::play(std::span<const std::uint8_t> events) {
  events_ = ByteReader(events);
  clocks_ = ClockSteps{};
  playing_ = true;
}

bool ReplayIo::frame_decision(CycleDecision& out) {
  ByteReader ahead = events_;
  ClockSteps clocks = clocks_;
  RecordedEvent e;
  const char* malformed = nullptr;
  while (ahead.remaining() > 0) {
    if (!read_event(ahead, clocks, e, unused_scan_, malformed)) return false;
    if (e.tag == EventTag::kDecision) {
      out = e.decision;
      return true;
    }
  }
  return false;
}

std::uint8_t ReplayIo::peek_tag() const {
  ByteReader copy = events_;
  return copy.remaining() > 0 ? copy.u8() : 0;
}

void ReplayIo::diverge(const char* what) {
  if (difference_.empty()) difference_.assign(what);
}

const RecordedEvent* ReplayIo::take(EventTag tag, hal::LidarScan* scan) {
  if (!playing_ || diverged()) return nullptr;
  hal::FixedString<256> what;
  if (events_.remaining() == 0) {
    what.format("the firmware made %s where the recording's cycle has no more calls",
                to_string(tag));
    diverge(what.c_str());
    return nullptr;
  }
  const auto recorded = static_cast<EventTag>(peek_tag());
  if (recorded != tag) {
    what.format("the firmware made %s where the recording has %s", to_string(tag),
                to_string(recorded));
    diverge(what.c_str());
    return nullptr;
  }
  const char* malformed = nullptr;
  if (!read_event(events_, clocks_, event_, scan != nullptr ? *scan : unused_scan_, malformed)) {
    what.format("the recording is malformed: %s", malformed);
    diverge(what.c_str());
    return nullptr;
  }
  return &event_;
}

hal::ReadResult ReplayIo::Lidar::read_latest(hal::LidarScan& out) {
  const RecordedEvent* e = r_.take(EventTag::kLidarRead, &out);
  return e != nullptr ? static_cast<hal::ReadResult>(e->result) : hal::ReadResult::kUnavailable;
}

hal::DeviceHealth ReplayIo::Lidar::health() const {
  const RecordedEvent* e = r_.take(EventTag::kLidarHealth);
  return e != nullptr ? e->health : unknown_health();
}

hal::ReadResult ReplayIo::Camera::read_latest(hal::RgbdFrame& out) {
  const RecordedEvent* e = r_.take(EventTag::kCameraRead);
  if (e == nullptr) return hal::ReadResult::kUnavailable;
  const auto result = static_cast<hal::ReadResult>(e->result);
  if (result == hal::ReadResult::kNew) {
    out.stamp_ns = e->frame_stamp_ns;
    out.sequence = e->frame_sequence;
    out.intrinsics = e->frame_intrinsics;
  }
  return result;
}

hal::DeviceHealth ReplayIo::Camera::health() const {
  const RecordedEvent* e = r_.take(EventTag::kCameraHealth);
  return e != nullptr ? e->health : unknown_health();
}

hal::ReadResult ReplayIo::People::read_latest(hal::DetectedPeople& out) {
  const RecordedEvent* e = r_.take(EventTag::kPeopleRead);
  if (e == nullptr) return hal::ReadResult::kUnavailable;
  const auto result = static_cast<hal::ReadResult>(e->result);
  if (result == hal::ReadResult::kNew) out = e->people;
  return result;
}

hal::DeviceHealth ReplayIo::People::health() const {
  const RecordedEvent* e = r_.take(EventTag::kPeopleHealth);
  return e != nullptr ? e->health : unknown_health();
}

hal::CommandResult ReplayIo::Base::command(const hal::VelocityCommand& cmd) {
  const RecordedEvent* e = r_.take(EventTag::kBaseCommand);
  if (e == nullptr) return hal::CommandResult::kRejected;
  const hal::VelocityCommand& recorded = e->command;
  const bool same = std::memcmp(&recorded.vx_mps, &cmd.vx_mps, sizeof(float)) == 0 &&
                    std::memcmp(&recorded.vy_mps, &cmd.vy_mps, sizeof(float)) == 0 &&
                    std::memcmp(&recorded.wz_radps, &cmd.wz_radps, sizeof(float)) == 0 &&
                    recorded.stamp_ns == cmd.stamp_ns;
  if (!same) {
    hal::FixedString<256> what;
    what.format(
        "base command: recorded (%.9g, %.9g, %.9g) at %lld ns, replayed (%.9g, %.9g, %.9g) "
        "at %lld ns",
        recorded.vx_mps, recorded.vy_mps, recorded.wz_radps,
        static_cast<long long>(recorded.stamp_ns), cmd.vx_mps, cmd.vy_mps, cmd.wz_radps,
        static_cast<long long>(cmd.stamp_ns));
    r_.diverge(what.c_str());
  }
  return static_cast<hal::CommandResult>(e->result);
}

hal::CommandResult ReplayIo::Base::stop(hal::TimeNs now_ns) {
  const RecordedEvent* e = r_.take(EventTag::kBaseStop);
  if (e == nullptr) return hal::CommandResult::kRejected;
  if (e->time_ns != now_ns) r_.diverge("base stop: at another time than recorded");
  return static_cast<hal::CommandResult>(e->result);
}

hal::ReadResult ReplayIo::Base::read_odometry(hal::Odometry& out) {
  const RecordedEvent* e = r_.take(EventTag::kBaseRead);
  if (e == nullptr) return hal::ReadResult::kUnavailable;
  const auto result = static_cast<hal::ReadResult>(e->result);
  if (result == hal::ReadResult::kNew) out = e->odometry;
  return result;
}

hal::DeviceHealth ReplayIo::Base::health() const {
  const RecordedEvent* e = r_.take(EventTag::kBaseHealth);
  return e != nullptr ? e->health : unknown_health();
}

hal::TimeNs ReplayIo::Clock::now_ns() const {
  const RecordedEvent* e = r_.take(tag_);
  if (e != nullptr) last_ns_ = e->time_ns;
  return last_ns_;
}

hal::LinkReceive ReplayIo::Command::receive(std::span<char> buffer, std::size_t& length,
                                            hal::LinkPeer& from) {
  length = 0;
  const RecordedEvent* e = r_.take(EventTag::kLinkReceive);
  if (e == nullptr) return hal::LinkReceive::kNone;
  const auto result = static_cast<hal::LinkReceive>(e->result);
  if (result == hal::LinkReceive::kNone) return result;
  if (e->text.size() > buffer.size()) {
    r_.diverge("a recorded command line is longer than the channel's buffer");
    return hal::LinkReceive::kNone;
  }
  from = e->peer;
  std::memcpy(buffer.data(), e->text.data(), e->text.size());
  length = e->text.size();
  return result;
}

bool ReplayIo::Command::send(const hal::LinkPeer& to, std::span<const char> message) {
  const RecordedEvent* e = r_.take(EventTag::kLinkSend);
  if (e == nullptr) return false;
  if (!(e->peer == to) || e->sent_size != message.size() ||
      e->sent_hash != fnv1a(message.data(), message.size())) {
    hal::FixedString<256> what;
    what.format("a reply or telemetry message differs (%u bytes recorded, %zu replayed)",
                e->sent_size, message.size());
    r_.diverge(what.c_str());
  }
  return e->sent;
}

}  // namespace socnav::firmware
