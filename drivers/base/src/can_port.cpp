#include "socnav/drivers/base/can_port.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstring>

namespace socnav::drivers::base {

static_assert(sizeof(CanFrame) == sizeof(can_frame));
static_assert(offsetof(CanFrame, data) == offsetof(can_frame, data));
static_assert(kCanErrorFlag == CAN_ERR_FLAG && kCanRemoteFlag == CAN_RTR_FLAG &&
              kCanExtendedFlag == CAN_EFF_FLAG);

namespace {

// More filters than a base's three drives need (heartbeat, EMCY, SDO replies and TPDOs each).
constexpr std::size_t kMaxFilters = 32;

hal::Error io_error(const char* what, std::string_view interface, int err) {
  return hal::Error::make(hal::ErrorCode::kIo, "CAN %.*s: %s: %s",
                          static_cast<int>(interface.size()), interface.data(), what,
                          std::strerror(err));
}

}  // namespace

hal::Status CanPort::open_socketcan(std::string_view interface,
                                    std::span<const std::uint32_t> ids) {
  close();
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "CAN interface '%.*s': a name of 1 to %d characters is needed",
                            static_cast<int>(interface.size()), interface.data(), IFNAMSIZ - 1);
  }
  if (ids.size() > kMaxFilters) {
    return hal::Error::make(hal::ErrorCode::kCapacity, "CAN %.*s: %zu filters, at most %zu",
                            static_cast<int>(interface.size()), interface.data(), ids.size(),
                            kMaxFilters);
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT) {
      return hal::Error::make(hal::ErrorCode::kUnavailable,
                              "CAN %.*s: this kernel has no SocketCAN (socket(PF_CAN): %s)",
                              static_cast<int>(interface.size()), interface.data(),
                              std::strerror(err));
    }
    return io_error("socket(PF_CAN)", interface, err);
  }
  fd_ = fd;
  ifreq request{};
  std::memcpy(request.ifr_name, interface.data(), interface.size());
  if (::ioctl(fd_, SIOCGIFINDEX, &request) != 0) {
    const int err = errno;
    close();
    return hal::Error::make(hal::ErrorCode::kNotFound, "CAN %.*s: no such interface (%s)",
                            static_cast<int>(interface.size()), interface.data(),
                            std::strerror(err));
  }
  std::array<can_filter, kMaxFilters> filters{};
  for (std::size_t k = 0; k < ids.size(); ++k) {
    filters[k].can_id = ids[k] & CAN_SFF_MASK;
    filters[k].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  const can_err_mask_t errors = CAN_ERR_MASK;
  if ((!ids.empty() &&
       ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                    static_cast<socklen_t>(ids.size() * sizeof(can_filter))) != 0) ||
      ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0) {
    const int err = errno;
    close();
    return io_error("setsockopt", interface, err);
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = request.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int err = errno;
    close();
    return io_error("bind", interface, err);
  }
  return hal::Status::success();
}

hal::Status CanPort::open_pair(CanPort& a, CanPort& b) {
  a.close();
  b.close();
  int fds[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, fds) != 0) {
    return io_error("socketpair", "pair", errno);
  }
  a.fd_ = fds[0];
  b.fd_ = fds[1];
  return hal::Status::success();
}

void CanPort::open_memory_pair(CanMemoryLink& link, CanPort& a, CanPort& b) {
  a.close();
  b.close();
  link.a_to_b.clear();
  link.b_to_a.clear();
  a.outbox_ = b.inbox_ = &link.a_to_b;
  b.outbox_ = a.inbox_ = &link.b_to_a;
}

void CanPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  inbox_ = outbox_ = nullptr;
  health_ = {};
}

bool CanPort::send(const CanFrame& frame) {
  if (outbox_ != nullptr) {
    if (!outbox_->full()) return outbox_->push(frame);
    ++health_.send_drops;
    return false;
  }
  for (int attempt = 0; fd_ >= 0 && attempt < kSendAttempts; ++attempt) {
    const ssize_t n = ::send(fd_, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof frame)) return true;
    if (n < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EINTR)) {
      ++health_.send_retries;
      continue;
    }
    break;
  }
  ++health_.send_drops;
  return false;
}

CanPort::Read CanPort::read_one(CanFrame& frame) {
  if (inbox_ != nullptr) return inbox_->pop(frame) ? Read::kFrame : Read::kNothing;
  if (fd_ < 0) return Read::kNothing;
  // MSG_TRUNC: a datagram longer than a frame reports its real size and is refused whole.
  const ssize_t n = ::recv(fd_, &frame, sizeof frame, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    return (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? Read::kNothing
                                                                       : Read::kError;
  }
  return n == static_cast<ssize_t>(sizeof frame) ? Read::kFrame : Read::kMalformed;
}

bool CanPort::receive(CanFrame& frame) {
  for (int skipped = 0; skipped <= kMaxSkippedPerReceive; ++skipped) {
    const Read read = read_one(frame);
    if (read == Read::kNothing) return false;
    if (read == Read::kError) {
      ++health_.receive_errors;
      return false;
    }
    if (read == Read::kMalformed || frame.dlc > 8) {
      ++health_.malformed;
      continue;
    }
    if ((frame.id & kCanErrorFlag) != 0) {
      note_error_frame(frame);
      continue;
    }
    return true;
  }
  return false;
}

bool CanPort::wait_readable(hal::TimeNs timeout_ns) const {
  if (inbox_ != nullptr) return !inbox_->empty();  // nothing else can fill it meanwhile
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const int ms =
      static_cast<int>(timeout_ns <= 0 ? 0 : (timeout_ns + hal::kNsPerMs - 1) / hal::kNsPerMs);
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN) != 0;
}

void CanPort::note_error_frame(const CanFrame& frame) {
  ++health_.error_frames;
  const std::uint32_t kind = frame.id & CAN_ERR_MASK;
  if ((kind & CAN_ERR_BUSOFF) != 0) health_.bus_off = true;
  if ((kind & CAN_ERR_RESTARTED) != 0) health_.bus_off = false;
  if ((kind & CAN_ERR_CRTL) != 0) {
    const std::uint8_t state = frame.data[1];
    if ((state & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      health_.error_passive = true;
    }
    if ((state & CAN_ERR_CRTL_ACTIVE) != 0) health_.error_passive = false;
  }
}

}  // namespace socnav::drivers::base
