#pragma once
// Hand-written fakes of the HAL for firmware tests: a settable clock and a base that records what
// it was told.
#include <cstdint>

#include "socnav/hal/base.hpp"
#include "socnav/hal/clock.hpp"

namespace socnav::firmware::testing {

class FakeClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const override { return now_ns_; }
  void advance_us(std::int64_t us) { now_ns_ += us * hal::kNsPerUs; }
  void set_ns(hal::TimeNs t) { now_ns_ = t; }

 private:
  hal::TimeNs now_ns_ = 1'000'000'000;
};

class FakeBase final : public hal::Base {
 public:
  hal::CommandResult command(const hal::VelocityCommand& cmd) override {
    last = cmd;
    ++commands;
    return reject ? hal::CommandResult::kRejected : hal::CommandResult::kSent;
  }
  hal::CommandResult stop(hal::TimeNs now_ns) override {
    ++stops;
    last = hal::VelocityCommand::stop(now_ns);
    return hal::CommandResult::kSent;
  }
  hal::ReadResult read_odometry(hal::Odometry& out) override {
    out = odometry;
    return hal::ReadResult::kNew;
  }
  hal::DeviceHealth health() const override { return health_state; }

  hal::VelocityCommand last;
  hal::Odometry odometry;
  hal::DeviceHealth health_state{hal::DeviceState::kOk};
  int commands = 0;
  int stops = 0;
  bool reject = false;
};

}  // namespace socnav::firmware::testing
