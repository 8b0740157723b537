#pragma once
// The CANopen heartbeat consumer: each watched node must send its heartbeat (0x700 + node) within
// its timeout, and the monitor says which are alive, in what NMT state, how often each went
// silent, and which booted again (a boot-up message from a node already seen: it was reset,
// and has lost its configuration). Fixed capacity, no heap, no I/O: the master feeds it frames
// and the time.
#include <array>
#include <cstddef>
#include <cstdint>

#include "socnav/drivers/base/can_frame.hpp"
#include "socnav/drivers/base/canopen_frames.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base {

struct NodeHeartbeat {
  std::uint8_t node = 0;
  hal::TimeNs timeout_ns = 0;
  bool seen = false;  // any heartbeat since watching began
  NmtState state = NmtState::kBootUp;
  hal::TimeNs last_ns = 0;
  bool silent = false;        // overdue now
  std::uint32_t misses = 0;   // times it went overdue
  std::uint32_t reboots = 0;  // boot-up messages after the first heartbeat
};

class HeartbeatMonitor {
 public:
  static constexpr std::size_t kMaxNodes = 8;  // the base has three drives

  // Watches `node` (1..127), whose heartbeat must come within `timeout_ns`, counted from `now_ns`
  // until the first one.
  hal::Status watch(std::uint8_t node, hal::TimeNs timeout_ns, hal::TimeNs now_ns);
  // Takes `frame` if it is a watched node's heartbeat (true), else leaves it (false).
  bool note(const CanFrame& frame, hal::TimeNs now_ns);
  // Marks each node whose heartbeat is overdue at `now_ns` silent, counting a miss once a lapse.
  void check(hal::TimeNs now_ns);

  // Nothing when `node` is not watched.
  const NodeHeartbeat* node(std::uint8_t node) const;
  bool all_alive() const;  // every watched node seen and not silent
  std::size_t size() const { return count_; }

 private:
  NodeHeartbeat* find(std::uint8_t node);

  std::array<NodeHeartbeat, kMaxNodes> nodes_{};
  std::size_t count_ = 0;
};

}  // namespace socnav::drivers::base
