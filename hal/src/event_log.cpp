#include "socnav/hal/event_log.hpp"

#include <cstdarg>
#include <cstdio>

namespace socnav::hal {

bool EventLog::record(TimeNs now_ns, Severity severity, std::uint16_t id, const char* fmt, ...) {
  ++total_;
  Throttle* slot = nullptr;
  for (Throttle& t : throttles_) {
    if (t.used && t.id == id) {
      slot = &t;
      break;
    }
  }
  if (slot != nullptr && now_ns - slot->last_written_ns < repeat_interval_ns_) {
    // Fold into the earlier line if the ring still holds it.
    const std::uint64_t oldest_line = written_ - events_.size();
    if (slot->line >= oldest_line) ++events_[slot->line - oldest_line].repeats;
    return false;
  }
  if (slot == nullptr) {
    // A free slot, or else the one written longest ago.
    slot = &throttles_[0];
    for (Throttle& t : throttles_) {
      if (!t.used) {
        slot = &t;
        break;
      }
      if (t.last_written_ns < slot->last_written_ns) slot = &t;
    }
  }

  Event event;
  event.stamp_ns = now_ns;
  event.severity = severity;
  event.id = id;
  va_list args;
  va_start(args, fmt);
  event.text.vformat(fmt, args);
  va_end(args);
  events_.push(event);

  *slot = Throttle{id, now_ns, static_cast<std::size_t>(written_), true};
  ++written_;
  return true;
}

void EventLog::clear() {
  events_.clear();
  for (Throttle& t : throttles_) t = Throttle{};
  written_ = 0;
  total_ = 0;
}

}  // namespace socnav::hal
