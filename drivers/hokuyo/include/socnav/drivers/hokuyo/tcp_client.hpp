#pragma once
// A non-blocking TCP client for a sensor on the robot's network: connect, read what has arrived,
// write short commands. No call waits: connection progress and data are polled. The address must
// be numeric (192.168.0.10): a name lookup could block the loop.
#include <cstdint>
#include <span>
#include <string_view>

#include "socnav/hal/result.hpp"

namespace socnav::drivers::hokuyo {

class TcpClient {
 public:
  enum class Progress : std::uint8_t { kConnecting, kConnected, kFailed };

  TcpClient() = default;
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;
  ~TcpClient() { close(); }

  static bool numeric_address(std::string_view address);
  // Starts connecting; the result is learnt through poll_connect().
  hal::Status start_connect(std::string_view address, std::uint16_t port);
  Progress poll_connect();
  bool connected() const { return fd_ >= 0 && connected_; }

  // Copies what has arrived into `out`: the byte count, 0 when nothing is waiting, or -1 when the
  // peer closed the connection or it failed (then it is closed).
  long read_available(std::span<char> out);
  // Queues `bytes` for sending. False (and the connection closed) when they cannot all be queued
  // at once: commands are a few bytes, so a full send buffer means a dead peer.
  bool send(std::string_view bytes);
  void close();
  int last_error() const { return last_errno_; }
  // The last error in words; an orderly close by the peer is not an error of the link.
  const char* last_error_text() const;

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool closed_by_peer_ = false;
  int last_errno_ = 0;
};

}  // namespace socnav::drivers::hokuyo
