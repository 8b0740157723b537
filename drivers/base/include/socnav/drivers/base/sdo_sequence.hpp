#pragma once
// A list of expedited SDO downloads to one node, one request in flight at a time, each with a
// reply timeout: the drive's set-up at bring-up. No blocking: service() sends the next request
// when the last was answered, note() takes the replies. A failure names the node, the object and
// the reason.
#include <cstddef>
#include <cstdint>
#include <span>

#include "socnav/drivers/base/can_frame.hpp"
#include "socnav/drivers/base/can_port.hpp"
#include "socnav/drivers/base/drive_pdo.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base {

class SdoSequence {
 public:
  enum class State : std::uint8_t { kIdle, kRunning, kDone, kFailed };

  void start(std::uint8_t node, std::span<const SdoWrite> writes, hal::TimeNs timeout_ns);
  // Sends the next write when none is in flight; fails the sequence on a timeout.
  void service(CanPort& port, hal::TimeNs now_ns);
  // Takes `frame` if it is this node's SDO reply (true).
  bool note(const CanFrame& frame);

  State state() const { return state_; }
  std::uint8_t node() const { return node_; }
  std::size_t done() const { return next_; }
  const hal::FixedString<160>& failure() const { return failure_; }

 private:
  void fail(const char* reason, std::uint32_t code);

  std::uint8_t node_ = 0;
  std::span<const SdoWrite> writes_;
  hal::TimeNs timeout_ns_ = 0;
  std::size_t next_ = 0;
  bool in_flight_ = false;
  bool trying_ = false;      // the queue refused the request; it is sent again
  hal::TimeNs sent_ns_ = 0;  // of the request in flight, or of the first try
  State state_ = State::kIdle;
  hal::FixedString<160> failure_;
};

}  // namespace socnav::drivers::base
