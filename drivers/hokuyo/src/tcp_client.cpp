#include "socnav/drivers/hokuyo/tcp_client.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "socnav/drivers/net/ipv4.hpp"
#include "socnav/hal/fixed_string.hpp"

namespace socnav::drivers::hokuyo {

bool TcpClient::numeric_address(std::string_view address) {
  std::uint32_t parsed = 0;
  return net::parse_ipv4(address, parsed);
}

hal::Status TcpClient::start_connect(std::string_view address, std::uint16_t port) {
  close();
  closed_by_peer_ = false;
  hal::FixedString<64> text;
  text.assign(address);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  if (inet_pton(AF_INET, text.c_str(), &to.sin_addr) != 1) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument, "'%s' is not a numeric IPv4 address",
                            text.c_str());
  }
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    last_errno_ = errno;
    return hal::Error::make(hal::ErrorCode::kIo, "socket: %s", std::strerror(errno));
  }
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // commands go out at once
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0) {
    connected_ = true;
  } else if (errno != EINPROGRESS) {
    last_errno_ = errno;
    close();
    return hal::Error::make(hal::ErrorCode::kIo, "connect %s:%u: %s", text.c_str(), port,
                            std::strerror(last_errno_));
  }
  return hal::Status::success();
}

TcpClient::Progress TcpClient::poll_connect() {
  if (fd_ < 0) return Progress::kFailed;
  if (connected_) return Progress::kConnected;
  pollfd p{fd_, POLLOUT, 0};
  if (::poll(&p, 1, 0) == 0) return Progress::kConnecting;
  int error = 0;
  socklen_t length = sizeof error;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) {
    last_errno_ = error != 0 ? error : errno;
    closed_by_peer_ = false;
    close();
    return Progress::kFailed;
  }
  connected_ = true;
  return Progress::kConnected;
}

long TcpClient::read_available(std::span<char> out) {
  if (!connected()) return -1;
  if (out.empty()) return 0;
  const ssize_t n = ::recv(fd_, out.data(), out.size(), MSG_DONTWAIT);
  if (n > 0) return static_cast<long>(n);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  closed_by_peer_ = n == 0;
  last_errno_ = n == 0 ? 0 : errno;
  close();
  return -1;
}

const char* TcpClient::last_error_text() const {
  return closed_by_peer_ ? "the peer closed the connection" : std::strerror(last_errno_);
}

bool TcpClient::send(std::string_view bytes) {
  if (!connected()) return false;
  const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(bytes.size())) return true;
  last_errno_ = n < 0 ? errno : EAGAIN;
  closed_by_peer_ = false;
  close();
  return false;
}

void TcpClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  connected_ = false;
}

}  // namespace socnav::drivers::hokuyo
