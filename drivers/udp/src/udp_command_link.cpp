#include "socnav/drivers/udp/udp_command_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "socnav/drivers/net/ipv4.hpp"

namespace socnav::drivers::udp {

hal::Status UdpCommandLink::open(std::string_view address, std::uint16_t port) {
  close();
  std::uint32_t host = 0;
  if (!net::parse_ipv4(address, host)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "command channel: '%.*s' is not an IPv4 address",
                            static_cast<int>(address.size()), address.data());
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    return hal::Error::make(hal::ErrorCode::kIo, "command channel: socket: %s",
                            std::strerror(errno));
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(port);
  local.sin_addr.s_addr = htonl(host);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int err = errno;
    close();
    return hal::Error::make(hal::ErrorCode::kIo, "command channel: bind %.*s:%u: %s",
                            static_cast<int>(address.size()), address.data(), port,
                            std::strerror(err));
  }
  socklen_t size = sizeof local;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size);
  port_ = ntohs(local.sin_port);
  loopback_ = net::is_loopback(host);
  return hal::Status::success();
}

void UdpCommandLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  port_ = 0;
}

hal::LinkReceive UdpCommandLink::receive(std::span<char> buffer, std::size_t& length,
                                         hal::LinkPeer& from) {
  length = 0;
  if (fd_ < 0) return hal::LinkReceive::kNone;
  sockaddr_in peer{};
  socklen_t peer_size = sizeof peer;
  // MSG_TRUNC: the datagram's real length, so an oversized one is told from one that fits.
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&peer), &peer_size);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++receive_errors_;
    return hal::LinkReceive::kNone;
  }
  from.address = ntohl(peer.sin_addr.s_addr);
  from.port = ntohs(peer.sin_port);
  const std::size_t size = static_cast<std::size_t>(n);
  length = size < buffer.size() ? size : buffer.size();
  return size > buffer.size() ? hal::LinkReceive::kOversized : hal::LinkReceive::kMessage;
}

bool UdpCommandLink::send(const hal::LinkPeer& to, std::span<const char> message) {
  if (fd_ < 0) return false;
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(to.port);
  peer.sin_addr.s_addr = htonl(to.address);
  const ssize_t n = ::sendto(fd_, message.data(), message.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  return n == static_cast<ssize_t>(message.size());
}

}  // namespace socnav::drivers::udp
