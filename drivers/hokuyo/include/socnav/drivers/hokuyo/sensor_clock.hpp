#pragma once
// Maps the sensor's timestamps to host monotonic time. The sensor counts milliseconds in 24 bits
// and wraps every 16,777.216 s (about 4.66 h); `RS` resets the counter.
//  - TM1 exchanges give the offset: the sensor read its clock somewhere between our request and
//    its reply, so the midpoint of the exchange with the shortest round trip is the estimate.
//  - Stamps are unwrapped against the previous one (a jump back by more than half the range is a
//    wrap).
//  - The loop reads the socket once a cycle, so "arrival" is when a scan was read, up to a cycle
//    after it came, and the TM exchanges made from the loop are as coarse. But the newest scan of
//    each read is fresh, so the smallest latency over a window of scans is the transport's own
//    (under a millisecond on the sensor's Ethernet): after each window the mapping is moved so
//    that this smallest latency equals the expected one (half the best TM round trip, at most
//    1 ms). A scan cannot be stamped after it was read, so a scan that maps later pulls the
//    mapping back at once. Together they follow drift without stopping the stream for TM.
#include <cstdint>

#include "socnav/hal/time.hpp"

namespace socnav::drivers::hokuyo {

class SensorClock {
 public:
  static constexpr std::uint32_t kWrap = 1u << 24;
  static constexpr std::uint32_t kDriftWindow = 100;  // scans (2.5 s at 40 Hz)

  void reset() { *this = SensorClock{}; }
  // One TM1 exchange: when the request left, when the reply arrived, and the sensor's reading.
  void add_sync_sample(hal::TimeNs sent_ns, hal::TimeNs received_ns, std::uint32_t sensor_ms);
  bool synchronised() const { return synchronised_; }

  // Host time of a sensor stamp. `received_ns` is when it reached us, less the time the sensor
  // kept measuring after the stamped instant (for a scan: from the stamp to its last step), so
  // that only transport and reading delay separate the two.
  hal::TimeNs to_host(std::uint32_t sensor_ms, hal::TimeNs received_ns);

  std::uint32_t wraps() const { return static_cast<std::uint32_t>(epoch_); }
  hal::TimeNs round_trip_ns() const { return best_round_trip_ns_; }
  hal::TimeNs offset_ns() const { return offset_ns_; }

 private:
  std::int64_t unwrap(std::uint32_t sensor_ms);

  bool synchronised_ = false;
  hal::TimeNs offset_ns_ = 0;  // host time at sensor time 0 of epoch 0
  hal::TimeNs best_round_trip_ns_ = 0;
  hal::TimeNs expected_latency_ns_ = 0;
  std::uint32_t last_raw_ = 0;
  std::int64_t epoch_ = 0;
  hal::TimeNs window_min_latency_ns_ = 0;
  std::uint32_t window_count_ = 0;
};

}  // namespace socnav::drivers::hokuyo
