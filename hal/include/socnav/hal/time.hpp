#pragma once
// Time in socnav is an integer count of nanoseconds on a monotonic clock. Names carry the unit.
#include <cstdint>

namespace socnav::hal {

using TimeNs = std::int64_t;  // a point on a monotonic clock, or a span of time
inline constexpr TimeNs kNsPerUs = 1'000;
inline constexpr TimeNs kNsPerMs = 1'000'000;
inline constexpr TimeNs kNsPerS = 1'000'000'000;

constexpr TimeNs us_to_ns(std::int64_t us) {
  return us * kNsPerUs;
}
constexpr TimeNs ms_to_ns(std::int64_t ms) {
  return ms * kNsPerMs;
}
constexpr double ns_to_s(TimeNs ns) {
  return static_cast<double>(ns) * 1e-9;
}
constexpr double ns_to_us(TimeNs ns) {
  return static_cast<double>(ns) * 1e-3;
}
constexpr double ns_to_ms(TimeNs ns) {
  return static_cast<double>(ns) * 1e-6;
}

}  // namespace socnav::hal
