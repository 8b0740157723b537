#pragma once
// A CAN bus end: Linux SocketCAN (PF_CAN, SOCK_RAW, CAN_RAW) bound to an interface, or one end of a
// socketpair(AF_UNIX, SOCK_SEQPACKET) that carries the same 16-byte frames, for machines whose
// kernel has no AF_CAN and for the simulated drives. Only opening differs: both are a
// non-blocking descriptor that reads and writes whole frames. Error frames (SocketCAN's, or a
// simulated controller's over the pair) are not handed on: they update the bus health.
// A third kind, two ends joined in memory, serves benches that pass millions of frames (the
// fuzzer): there a socket's two system calls a frame cost more than the CANopen code under test.
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/drivers/base/can_frame.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/ring_buffer.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::base {

struct CanBusHealth {
  bool bus_off = false;        // the controller left the bus; cleared when it restarts
  bool error_passive = false;  // its error counters passed 127; cleared back at error active
  std::uint32_t error_frames = 0;
  std::uint32_t send_retries = 0;  // a full transmit queue, tried again
  std::uint32_t send_drops = 0;    // still full after kSendAttempts, or another write error
  std::uint32_t receive_errors = 0;
  std::uint32_t malformed = 0;  // a read that was not one whole frame, or a dlc above 8
};

// The frames in flight between two ends opened with CanPort::open_memory_pair, one queue each
// way. Its owner keeps it alive while the ends are open.
struct CanMemoryLink {
  // About what a socketpair's default buffer holds of 16-byte datagrams.
  static constexpr std::size_t kFramesEachWay = 256;
  using Queue = hal::RingBuffer<CanFrame, kFramesEachWay>;
  Queue a_to_b;
  Queue b_to_a;
};

class CanPort {
 public:
  // A frame the transmit queue refuses (ENOBUFS, EAGAIN) is tried this many times in all.
  static constexpr int kSendAttempts = 3;

  CanPort() = default;
  CanPort(const CanPort&) = delete;
  CanPort& operator=(const CanPort&) = delete;
  ~CanPort() { close(); }

  // SocketCAN on `interface` (for example "can0"), receiving only the standard identifiers in
  // `ids` (all when empty) and the controller's error frames.
  hal::Status open_socketcan(std::string_view interface, std::span<const std::uint32_t> ids);
  // Two connected ends, each the other's bus.
  static hal::Status open_pair(CanPort& a, CanPort& b);
  // Two ends joined through `link`'s queues, with no descriptor. A frame sent into a full queue
  // is dropped, as a socket's full buffer drops it.
  static void open_memory_pair(CanMemoryLink& link, CanPort& a, CanPort& b);
  void close();
  bool is_open() const { return fd_ >= 0 || inbox_ != nullptr; }

  // Writes `frame` without blocking; false when it was dropped (counted in health()).
  bool send(const CanFrame& frame);
  // At most this many error or malformed frames are read past in one receive(), so that a bus
  // flooding them cannot hold the cycle; the rest wait for the next call.
  static constexpr int kMaxSkippedPerReceive = 64;

  // The next data frame waiting, without blocking; false when none is (or too many were
  // skipped).
  bool receive(CanFrame& frame);
  // Waits up to `timeout_ns` for something to read: for bring-up, never inside the cycle.
  bool wait_readable(hal::TimeNs timeout_ns) const;

  const CanBusHealth& health() const { return health_; }

 private:
  void note_error_frame(const CanFrame& frame);
  enum class Read { kFrame, kNothing, kMalformed, kError };
  // One frame-sized read, from the descriptor or the memory link.
  Read read_one(CanFrame& frame);

  int fd_ = -1;
  CanMemoryLink::Queue* inbox_ = nullptr;  // memory ends only
  CanMemoryLink::Queue* outbox_ = nullptr;
  CanBusHealth health_{};
};

}  // namespace socnav::drivers::base
