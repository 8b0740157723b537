#pragma once
// The base driver `none`: a dry run. It takes every command and moves nothing; its odometry
// stays where the robot stands, so the pose is the initial one, and it is fresh every read, so
// the supervisor lets the loop plan and command as it would on the robot. Each change of command
// is logged in a fixed ring for the program to print between cycles.
#include <cstdint>

#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/ring_buffer.hpp"

namespace socnav::firmware {

class DryRunBase final : public hal::Base {
 public:
  explicit DryRunBase(const hal::Clock& clock) : clock_(clock) {}

  hal::CommandResult command(const hal::VelocityCommand& cmd) override;
  hal::CommandResult stop(hal::TimeNs now_ns) override;
  hal::ReadResult read_odometry(hal::Odometry& out) override;
  hal::DeviceHealth health() const override;

  // The oldest logged change of command not yet taken; false when none.
  bool take_logged(hal::VelocityCommand& out) { return log_.pop(out); }
  std::uint64_t commands() const { return commands_; }
  std::uint64_t moving_commands() const { return moving_commands_; }
  std::uint64_t stops() const { return stops_; }
  // Changes the ring had no room for before they were taken.
  std::uint64_t log_overwritten() const { return log_.overwritten(); }

 private:
  const hal::Clock& clock_;
  hal::VelocityCommand last_;
  bool any_ = false;
  std::uint32_t sequence_ = 0;
  std::uint64_t commands_ = 0;
  std::uint64_t moving_commands_ = 0;
  std::uint64_t stops_ = 0;
  hal::RingBuffer<hal::VelocityCommand, 64> log_;
};

}  // namespace socnav::firmware
