#pragma once
// The robot's devices played back from a flight recording: each HAL call takes the next event of
// the current frame, which must be the same call, and gives back what the device gave then. The
// outputs (base commands and stops, replies sent) are compared with the recorded ones. The first
// call that does not match ends the replay's agreement: it is kept, named, and every later call
// gets a safe answer (no data, a stopped base) until the replayer reports it.
#include <span>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recording_file.hpp"
#include "socnav/firmware/robot_io.hpp"
#include "socnav/hal/fixed_string.hpp"

namespace socnav::firmware {

class ReplayIo {
 public:
  explicit ReplayIo(const Recording& recording);
  ReplayIo(const ReplayIo&) = delete;
  ReplayIo& operator=(const ReplayIo&) = delete;

  // The devices the recording had (a device it lacked is absent here too).
  const RobotIo& io() const { return io_; }

  // The events the devices answer from until the next call (a frame's, after its header).
  // Before the first call the devices answer without a recording: the firmware's own init.
  void play(std::span<const std::uint8_t> events);
  // The next event's tag, without taking it (0 at the frame's end).
  std::uint8_t peek_tag() const;
  // The decision at the end of the frame being played, read ahead (false: there is none).
  bool frame_decision(CycleDecision& out);
  // The reader, for the frame's decision after its device calls.
  ByteReader& reader() { return events_; }

  bool diverged() const { return !difference_.empty(); }
  const hal::FixedString<256>& difference() const { return difference_; }
  // Marks a divergence found outside the devices (by the replayer).
  void diverge(const char* what);

 private:
  // The next event, if it is `tag` (a scan read's scan into `scan`): else the divergence is
  // noted and null returned.
  const RecordedEvent* take(EventTag tag, hal::LidarScan* scan = nullptr);

  class Lidar final : public hal::Lidar {
   public:
    explicit Lidar(ReplayIo& r) : r_(r) {}
    hal::ReadResult read_latest(hal::LidarScan& out) override;
    hal::DeviceHealth health() const override;

   private:
    ReplayIo& r_;
  };
  class Camera final : public hal::RgbdCamera {
   public:
    explicit Camera(ReplayIo& r) : r_(r) {}
    hal::ReadResult read_latest(hal::RgbdFrame& out) override;
    hal::CameraIntrinsics intrinsics() const override { return r_.recording_.intrinsics; }
    hal::DeviceHealth health() const override;

   private:
    ReplayIo& r_;
  };
  class People final : public hal::PeopleDetector {
   public:
    explicit People(ReplayIo& r) : r_(r) {}
    hal::ReadResult read_latest(hal::DetectedPeople& out) override;
    hal::DeviceHealth health() const override;

   private:
    ReplayIo& r_;
  };
  class Base final : public hal::Base {
   public:
    explicit Base(ReplayIo& r) : r_(r) {}
    hal::CommandResult command(const hal::VelocityCommand& cmd) override;
    hal::CommandResult stop(hal::TimeNs now_ns) override;
    hal::ReadResult read_odometry(hal::Odometry& out) override;
    hal::DeviceHealth health() const override;

   private:
    ReplayIo& r_;
  };
  class Clock final : public hal::Clock {
   public:
    Clock(ReplayIo& r, EventTag tag) : r_(r), tag_(tag) {}
    hal::TimeNs now_ns() const override;

   private:
    ReplayIo& r_;
    EventTag tag_;
    mutable hal::TimeNs last_ns_ = 0;
  };
  class Command final : public hal::CommandLink {
   public:
    explicit Command(ReplayIo& r) : r_(r) {}
    hal::LinkReceive receive(std::span<char> buffer, std::size_t& length,
                             hal::LinkPeer& from) override;
    bool send(const hal::LinkPeer& to, std::span<const char> message) override;
    bool loopback_only() const override { return r_.recording_.command_loopback_only; }

   private:
    ReplayIo& r_;
  };

  // A health the recording did not give (before play, or after a divergence).
  static hal::DeviceHealth unknown_health() { return {hal::DeviceState::kDisconnected, 0, 0, 0}; }

  const Recording& recording_;
  ByteReader events_{{}};
  ClockSteps clocks_;
  RecordedEvent event_;
  hal::LidarScan unused_scan_;  // where take() would put a scan no caller asked for
  bool playing_ = false;
  hal::FixedString<256> difference_;
  Lidar lidar_{*this};
  Camera camera_{*this};
  People people_{*this};
  Base base_{*this};
  Clock world_clock_{*this, EventTag::kWorldClock};
  Clock timing_clock_{*this, EventTag::kTimingClock};
  Command command_{*this};
  RobotIo io_;
};

}  // namespace socnav::firmware
