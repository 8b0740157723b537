#pragma once
// The devices as the firmware sees them when it records: each HAL device of the robot behind a tap
// that passes every call through and appends the call's result (and, for the outputs, what was
// asked) to the flight recorder's open frame. Reading the recording back in the same order gives
// a replay the very inputs the loop had (replay_io.hpp). A tap adds no heap and no blocking.
#include "socnav/firmware/flight_recorder.hpp"
#include "socnav/firmware/robot_io.hpp"

namespace socnav::firmware {

class RecordingTaps {
 public:
  // `inner` must outlive the taps; its base and clocks may be set later, before the first call.
  RecordingTaps(const RobotIo& inner, FlightRecorder& recorder);
  RecordingTaps(const RecordingTaps&) = delete;
  RecordingTaps& operator=(const RecordingTaps&) = delete;

  // Re-reads which devices `inner` has (at init): a device it lacks stays absent here too.
  void refresh();
  const RobotIo& io() const { return io_; }

 private:
  class LidarTap final : public hal::Lidar {
   public:
    explicit LidarTap(RecordingTaps& t) : t_(t) {}
    hal::ReadResult read_latest(hal::LidarScan& out) override;
    hal::DeviceHealth health() const override;

   private:
    RecordingTaps& t_;
  };
  class CameraTap final : public hal::RgbdCamera {
   public:
    explicit CameraTap(RecordingTaps& t) : t_(t) {}
    hal::ReadResult read_latest(hal::RgbdFrame& out) override;
    hal::CameraIntrinsics intrinsics() const override { return t_.inner_.camera->intrinsics(); }
    hal::DeviceHealth health() const override;

   private:
    RecordingTaps& t_;
  };
  class PeopleTap final : public hal::PeopleDetector {
   public:
    explicit PeopleTap(RecordingTaps& t) : t_(t) {}
    hal::ReadResult read_latest(hal::DetectedPeople& out) override;
    hal::DeviceHealth health() const override;

   private:
    RecordingTaps& t_;
  };
  class BaseTap final : public hal::Base {
   public:
    explicit BaseTap(RecordingTaps& t) : t_(t) {}
    hal::CommandResult command(const hal::VelocityCommand& cmd) override;
    hal::CommandResult stop(hal::TimeNs now_ns) override;
    hal::ReadResult read_odometry(hal::Odometry& out) override;
    hal::DeviceHealth health() const override;

   private:
    RecordingTaps& t_;
  };
  class ClockTap final : public hal::Clock {
   public:
    ClockTap(RecordingTaps& t, const hal::Clock* const& inner, EventTag tag)
        : t_(t), inner_(inner), tag_(tag) {}
    hal::TimeNs now_ns() const override;

   private:
    RecordingTaps& t_;
    const hal::Clock* const& inner_;
    EventTag tag_;
  };
  class CommandTap final : public hal::CommandLink {
   public:
    explicit CommandTap(RecordingTaps& t) : t_(t) {}
    hal::LinkReceive receive(std::span<char> buffer, std::size_t& length,
                             hal::LinkPeer& from) override;
    bool send(const hal::LinkPeer& to, std::span<const char> message) override;
    bool loopback_only() const override { return t_.inner_.command->loopback_only(); }

   private:
    RecordingTaps& t_;
  };

  const RobotIo& inner_;
  FlightRecorder& recorder_;
  LidarTap lidar_{*this};
  CameraTap camera_{*this};
  PeopleTap people_{*this};
  BaseTap base_{*this};
  ClockTap world_clock_{*this, inner_.world_clock, EventTag::kWorldClock};
  ClockTap timing_clock_{*this, inner_.timing_clock, EventTag::kTimingClock};
  CommandTap command_{*this};
  RobotIo io_;
};

}  // namespace socnav::firmware
