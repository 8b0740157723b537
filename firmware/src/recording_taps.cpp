#include "socnav/firmware/recording_taps.hpp"

#include "socnav/firmware/recorded_values.hpp"

namespace socnav::firmware {

RecordingTaps::RecordingTaps(const RobotIo& inner, FlightRecorder& recorder)
    : inner_(inner), recorder_(recorder) {
  refresh();
}

void RecordingTaps::refresh() {
  io_ = inner_;
  io_.lidar = inner_.lidar != nullptr ? &lidar_ : nullptr;
  io_.camera = inner_.camera != nullptr ? &camera_ : nullptr;
  io_.people = inner_.people != nullptr ? &people_ : nullptr;
  io_.command = inner_.command != nullptr ? &command_ : nullptr;
  // The base and the clocks are bound by the firmware's constructor, before `inner` may have
  // them: their taps always stand in, and forward to whatever `inner` holds at each call.
  io_.base = &base_;
  io_.world_clock = &world_clock_;
  io_.timing_clock = &timing_clock_;
}

hal::ReadResult RecordingTaps::LidarTap::read_latest(hal::LidarScan& out) {
  const hal::ReadResult r = t_.inner_.lidar->read_latest(out);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kLidarRead)) {
    w->u8(static_cast<std::uint8_t>(r));
    if (r == hal::ReadResult::kNew) encode(*w, out);
  }
  return r;
}

hal::DeviceHealth RecordingTaps::LidarTap::health() const {
  const hal::DeviceHealth h = t_.inner_.lidar->health();
  if (ByteWriter* w = t_.recorder_.event(EventTag::kLidarHealth)) encode(*w, h);
  return h;
}

hal::ReadResult RecordingTaps::CameraTap::read_latest(hal::RgbdFrame& out) {
  const hal::ReadResult r = t_.inner_.camera->read_latest(out);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kCameraRead)) {
    w->u8(static_cast<std::uint8_t>(r));
    if (r == hal::ReadResult::kNew) encode_frame_header(*w, out);
  }
  return r;
}

hal::DeviceHealth RecordingTaps::CameraTap::health() const {
  const hal::DeviceHealth h = t_.inner_.camera->health();
  if (ByteWriter* w = t_.recorder_.event(EventTag::kCameraHealth)) encode(*w, h);
  return h;
}

hal::ReadResult RecordingTaps::PeopleTap::read_latest(hal::DetectedPeople& out) {
  const hal::ReadResult r = t_.inner_.people->read_latest(out);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kPeopleRead)) {
    w->u8(static_cast<std::uint8_t>(r));
    if (r == hal::ReadResult::kNew) encode(*w, out);
  }
  return r;
}

hal::DeviceHealth RecordingTaps::PeopleTap::health() const {
  const hal::DeviceHealth h = t_.inner_.people->health();
  if (ByteWriter* w = t_.recorder_.event(EventTag::kPeopleHealth)) encode(*w, h);
  return h;
}

hal::CommandResult RecordingTaps::BaseTap::command(const hal::VelocityCommand& cmd) {
  const hal::CommandResult r = t_.inner_.base->command(cmd);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kBaseCommand)) {
    encode(*w, cmd);
    w->u8(static_cast<std::uint8_t>(r));
  }
  return r;
}

hal::CommandResult RecordingTaps::BaseTap::stop(hal::TimeNs now_ns) {
  const hal::CommandResult r = t_.inner_.base->stop(now_ns);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kBaseStop)) {
    w->i64(now_ns);
    w->u8(static_cast<std::uint8_t>(r));
  }
  return r;
}

hal::ReadResult RecordingTaps::BaseTap::read_odometry(hal::Odometry& out) {
  const hal::ReadResult r = t_.inner_.base->read_odometry(out);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kBaseRead)) {
    w->u8(static_cast<std::uint8_t>(r));
    if (r == hal::ReadResult::kNew) encode(*w, out);
  }
  return r;
}

hal::DeviceHealth RecordingTaps::BaseTap::health() const {
  const hal::DeviceHealth h = t_.inner_.base->health();
  if (ByteWriter* w = t_.recorder_.event(EventTag::kBaseHealth)) encode(*w, h);
  return h;
}

hal::TimeNs RecordingTaps::ClockTap::now_ns() const {
  const hal::TimeNs t = inner_->now_ns();
  t_.recorder_.clock_reading(tag_, t);
  return t;
}

hal::LinkReceive RecordingTaps::CommandTap::receive(std::span<char> buffer, std::size_t& length,
                                                    hal::LinkPeer& from) {
  const hal::LinkReceive r = t_.inner_.command->receive(buffer, length, from);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kLinkReceive)) {
    w->u8(static_cast<std::uint8_t>(r));
    if (r != hal::LinkReceive::kNone) {
      w->u32(from.address);
      w->u16(from.port);
      w->text({buffer.data(), length});
    }
  }
  return r;
}

bool RecordingTaps::CommandTap::send(const hal::LinkPeer& to, std::span<const char> message) {
  const bool sent = t_.inner_.command->send(to, message);
  if (ByteWriter* w = t_.recorder_.event(EventTag::kLinkSend)) {
    w->u32(to.address);
    w->u16(to.port);
    w->u32(static_cast<std::uint32_t>(message.size()));
    w->u64(fnv1a(message.data(), message.size()));
    w->u8(sent ? 1 : 0);
  }
  return sent;
}

}  // namespace socnav::firmware
