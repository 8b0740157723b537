#pragma once
// The operator's link: whole messages in (one command line each), replies and telemetry out, to
// whichever peer sent or subscribed. Both directions are non-blocking: the loop polls it once a
// cycle and a message that cannot be sent now is dropped, never waited for.
#include <cstddef>
#include <cstdint>
#include <span>

namespace socnav::hal {

// Who a message came from (an IPv4 address and port on the UDP link).
struct LinkPeer {
  std::uint32_t address = 0;  // host byte order
  std::uint16_t port = 0;
  bool operator==(const LinkPeer&) const = default;
};

enum class LinkReceive : std::uint8_t {
  kNone,       // nothing waiting
  kMessage,    // a whole message was copied out
  kOversized,  // a message longer than the buffer arrived; its head was copied, the rest dropped
};

class CommandLink {
 public:
  virtual ~CommandLink() = default;
  // The next waiting message into `buffer`; `length` is the bytes copied.
  virtual LinkReceive receive(std::span<char> buffer, std::size_t& length, LinkPeer& from) = 0;
  // False when the message could not be handed to the link now (it is dropped).
  virtual bool send(const LinkPeer& to, std::span<const char> message) = 0;
  // Whether only this machine can reach it (bound to loopback, or in memory).
  virtual bool loopback_only() const = 0;
};

}  // namespace socnav::hal
