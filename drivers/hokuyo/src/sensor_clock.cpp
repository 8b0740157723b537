#include "socnav/drivers/hokuyo/sensor_clock.hpp"

#include <algorithm>

namespace socnav::drivers::hokuyo {

void SensorClock::add_sync_sample(hal::TimeNs sent_ns, hal::TimeNs received_ns,
                                  std::uint32_t sensor_ms) {
  const hal::TimeNs round_trip = std::max<hal::TimeNs>(0, received_ns - sent_ns);
  if (synchronised_ && round_trip >= best_round_trip_ns_) return;
  best_round_trip_ns_ = round_trip;
  expected_latency_ns_ = std::min<hal::TimeNs>(round_trip / 2, hal::kNsPerMs);
  const hal::TimeNs midpoint = sent_ns + round_trip / 2;
  sensor_ms &= kWrap - 1;
  epoch_ = 0;
  last_raw_ = sensor_ms;
  offset_ns_ = midpoint - static_cast<hal::TimeNs>(sensor_ms) * hal::kNsPerMs;
  window_count_ = 0;
  synchronised_ = true;
}

std::int64_t SensorClock::unwrap(std::uint32_t sensor_ms) {
  sensor_ms &= kWrap - 1;
  std::int64_t epoch = epoch_;
  if (sensor_ms < last_raw_ && last_raw_ - sensor_ms > kWrap / 2) {
    epoch = ++epoch_;  // wrapped forward
    last_raw_ = sensor_ms;
  } else if (sensor_ms > last_raw_ && sensor_ms - last_raw_ > kWrap / 2) {
    epoch = epoch_ - 1;  // a late stamp from before the last wrap
  } else {
    last_raw_ = std::max(last_raw_, sensor_ms);
  }
  return epoch * kWrap + sensor_ms;
}

hal::TimeNs SensorClock::to_host(std::uint32_t sensor_ms, hal::TimeNs received_ns) {
  const std::int64_t ms = unwrap(sensor_ms);
  if (!synchronised_) {
    // No TM exchange (yet): anchor on this arrival.
    offset_ns_ = received_ns - ms * hal::kNsPerMs;
    synchronised_ = true;
  }
  hal::TimeNs host = offset_ns_ + ms * hal::kNsPerMs;
  if (host > received_ns) {  // stamped after it arrived: our clock runs ahead of the sensor's
    offset_ns_ -= host - received_ns;
    host = received_ns;
  }
  const hal::TimeNs latency = received_ns - host;
  window_min_latency_ns_ = window_count_ == 0 ? latency : std::min(window_min_latency_ns_, latency);
  if (++window_count_ == kDriftWindow) {
    offset_ns_ += window_min_latency_ns_ - expected_latency_ns_;
    window_count_ = 0;
  }
  return host;
}

}  // namespace socnav::drivers::hokuyo
