#pragma once
// The command channel over UDP: one datagram is one command line, a reply goes back to its
// sender. UDP keeps the loop's side simple and bounded: no connections to accept or lose, no
// partial lines to reassemble, and a flood the loop does not read is dropped by the kernel's
// receive buffer instead of queuing work for it. The socket is non-blocking.
#include <cstdint>
#include <string_view>

#include "socnav/hal/command_link.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::drivers::udp {

class UdpCommandLink final : public hal::CommandLink {
 public:
  UdpCommandLink() = default;
  UdpCommandLink(const UdpCommandLink&) = delete;
  UdpCommandLink& operator=(const UdpCommandLink&) = delete;
  ~UdpCommandLink() override { close(); }

  // Binds to `address`:`port` (port 0: any free port, see port()).
  hal::Status open(std::string_view address, std::uint16_t port);
  void close();
  bool is_open() const { return fd_ >= 0; }
  std::uint16_t port() const { return port_; }

  hal::LinkReceive receive(std::span<char> buffer, std::size_t& length,
                           hal::LinkPeer& from) override;
  bool send(const hal::LinkPeer& to, std::span<const char> message) override;
  bool loopback_only() const override { return loopback_; }
  // Receive errors other than "nothing waiting" (counted, never fatal).
  std::uint32_t receive_errors() const { return receive_errors_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  bool loopback_ = true;
  std::uint32_t receive_errors_ = 0;
};

}  // namespace socnav::drivers::udp
