#pragma once
// What every simulated sensor shares with a real driver's link: the newest complete sample is
// handed out once, and an injected fault decides whether samples arrive and how health reads.
#include <cstdint>

#include "socnav/hal/device_health.hpp"

namespace socnav::hal::sim {

enum class SensorFault : std::uint8_t {
  kNone,
  kStall,       // connected, but no new data
  kDisconnect,  // the link is gone
};

class SensorLink {
 public:
  void reset() { *this = SensorLink{}; }
  void set_fault(SensorFault fault) { fault_ = fault; }
  // Whether the sensor delivers samples (a stalled or unplugged one sends nothing).
  bool delivering() const { return fault_ == SensorFault::kNone; }

  // A new complete sample with this sequence number is ready.
  void publish(std::uint32_t sequence) {
    published_sequence_ = sequence;
    has_sample_ = true;
  }

  // kNew (and the sample counts as taken) when a sample newer than the last one taken is ready.
  ReadResult take() {
    if (fault_ == SensorFault::kDisconnect) return ReadResult::kUnavailable;
    if (!has_sample_ || (taken_any_ && published_sequence_ == taken_sequence_)) {
      return ReadResult::kNoNewData;
    }
    taken_sequence_ = published_sequence_;
    taken_any_ = true;
    return ReadResult::kNew;
  }

  // A stall looks healthy from the driver's side: only the supervisor's freshness check sees it.
  DeviceHealth health() const {
    DeviceHealth health;
    health.state =
        fault_ == SensorFault::kDisconnect ? DeviceState::kDisconnected : DeviceState::kOk;
    return health;
  }

 private:
  SensorFault fault_ = SensorFault::kNone;
  std::uint32_t published_sequence_ = 0;
  std::uint32_t taken_sequence_ = 0;
  bool has_sample_ = false;
  bool taken_any_ = false;
};

}  // namespace socnav::hal::sim
