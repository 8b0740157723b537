#pragma once
// Warning events: what the supervisor and the drivers say about the run. A fixed ring of
// formatted lines, filled without heap or I/O inside the loop and printed by the programs after it.
// Repeats of the same event are throttled to one line per `repeat_interval_ns`, with a count.
#include <cstdint>

#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::hal {

enum class Severity : std::uint8_t { kInfo, kWarning, kError };
const char* to_string(Severity severity);

struct Event {
  TimeNs stamp_ns = 0;
  Severity severity = Severity::kInfo;
  std::uint16_t id = 0;       // what happened, from the emitter's own enumeration
  std::uint32_t repeats = 0;  // further occurrences folded into this line
  FixedString<120> text;
};

class EventLog {
 public:
  static constexpr std::size_t kCapacity = 256;
  static constexpr std::size_t kThrottleSlots = 32;

  explicit EventLog(TimeNs repeat_interval_ns = kNsPerS)
      : repeat_interval_ns_(repeat_interval_ns) {}

  // Records an event unless the same id was recorded less than the repeat interval ago, in which
  // case the earlier line's repeat count grows. Returns true when a line was written.
  __attribute__((format(printf, 5, 6))) bool record(TimeNs now_ns, Severity severity,
                                                    std::uint16_t id, const char* fmt, ...);

  const RingBuffer<Event, kCapacity>& events() const { return events_; }
  std::uint64_t total() const { return total_; }
  void clear();

 private:
  struct Throttle {
    std::uint16_t id = 0;
    TimeNs last_written_ns = 0;
    std::size_t line = 0;  // position of the line in write order
    bool used = false;
  };

  TimeNs repeat_interval_ns_;
  RingBuffer<Event, kCapacity> events_;
  Throttle throttles_[kThrottleSlots] = {};
  std::uint64_t written_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace socnav::hal
