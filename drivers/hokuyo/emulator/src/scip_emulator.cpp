#include "socnav/drivers/hokuyo/scip_emulator.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "socnav/drivers/hokuyo/scip_codec.hpp"
#include "socnav/drivers/hokuyo/sensor_clock.hpp"

namespace socnav::drivers::hokuyo {
namespace {

// A beam without an echo is sent as one of the sensor's error codes (a value below DMIN).
constexpr std::uint32_t kNoEchoCode = 1;

bool digits(std::string_view text, std::uint32_t& value) {
  if (text.empty()) return false;
  value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<std::uint32_t>(c - '0');
  }
  return true;
}

}  // namespace

hal::Status ScipEmulator::start(const EmulatedSensor& sensor, hal::TimeNs now, std::uint16_t port) {
  stop();
  sensor_ = sensor;
  start_ns_ = now_ns_ = now;
  clock_base_ms_ = sensor.clock_start_ms;
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0)
    return hal::Error::make(hal::ErrorCode::kIo, "emulator socket: %s", std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(port);
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof at;
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0 ||
      ::listen(listen_fd_, 1) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&at), &length) != 0) {
    const int error = errno;
    stop();
    return hal::Error::make(hal::ErrorCode::kIo, "emulator on port %u: %s", port,
                            std::strerror(error));
  }
  port_ = ntohs(at.sin_port);
  return hal::Status::success();
}

void ScipEmulator::stop() {
  drop_connection();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

void ScipEmulator::drop_connection() {
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = -1;
  in_size_ = out_size_ = 0;
  streaming_ = false;
  time_mode_ = false;
}

std::uint32_t ScipEmulator::sensor_ms(hal::TimeNs at) const {
  const auto elapsed_ms =
      static_cast<std::uint64_t>(std::max<hal::TimeNs>(0, at - start_ns_) / hal::kNsPerMs);
  return static_cast<std::uint32_t>((clock_base_ms_ + elapsed_ms) & (SensorClock::kWrap - 1));
}

void ScipEmulator::service(hal::TimeNs now) {
  now_ns_ = now;
  if (listen_fd_ < 0) return;
  if (client_fd_ < 0) {
    client_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (client_fd_ < 0) return;
    // Replies go out as they are written, as from the sensor (no Nagle delay on loopback).
    const int one = 1;
    ::setsockopt(client_fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ++counters_.connections;
  }
  // Commands: whole lines (LF, or CR LF).
  for (;;) {
    const ssize_t n =
        ::recv(client_fd_, in_.data() + in_size_, in_.size() - in_size_, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      drop_connection();  // the client went away
      return;
    }
    if (n < 0) break;
    in_size_ += static_cast<std::size_t>(n);
    std::size_t begin = 0;
    for (std::size_t i = 0; i < in_size_; ++i) {
      if (in_[i] != '\n') continue;
      std::string_view line(in_.data() + begin, i - begin);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (!line.empty()) handle_command(line);
      begin = i + 1;
    }
    if (begin == 0 && in_size_ == in_.size()) begin = in_size_;  // a line longer than any command
    std::memmove(in_.data(), in_.data() + begin, in_size_ - begin);
    in_size_ -= begin;
  }
  if (scan_pending_ && now >= pending_due_ns_) {
    scan_pending_ = false;
    stream_scan(last_scan_);
  }
  flush();
}

void ScipEmulator::handle_command(std::string_view line) {
  ++counters_.commands;
  const std::string_view command = line.substr(0, line.find(';'));
  const auto info = [&](auto&& lines) {
    queue_header(line, "00");
    lines();
    queue("\n");
  };
  if (command == "QT") {
    streaming_ = false;
    laser_on_ = false;
    reply_status(line, "00");
  } else if (command == "RS") {
    streaming_ = time_mode_ = laser_on_ = false;
    start_ns_ = now_ns_;
    clock_base_ms_ = 0;  // RS resets the sensor's clock
    reply_status(line, "00");
  } else if (command == "SCIP2.0") {
    reply_status(line, "0E");  // already speaking SCIP 2.0
  } else if (command == "VV") {
    info([&] {
      queue_info_line("VEND", "Hokuyo Automatic Co., Ltd.");
      queue_info_line("PROD", sensor_.model);
      queue_info_line("FIRM", "1.0.0 (emulated)");
      queue_info_line("PROT", "SCIP 2.0");
      queue_info_line("SERI", sensor_.serial);
    });
  } else if (command == "PP") {
    info([&] {
      hal::FixedString<16> v;
      queue_info_line("MODL", sensor_.model);
      const std::pair<const char*, std::uint32_t> values[] = {
          {"DMIN", sensor_.min_range_mm}, {"DMAX", sensor_.max_range_mm},
          {"ARES", sensor_.resolution},   {"AMIN", sensor_.first_step},
          {"AMAX", sensor_.last_step},    {"AFRT", sensor_.front_step},
          {"SCAN", sensor_.scan_rpm}};
      for (const auto& [key, value] : values) {
        v.format("%u", value);
        queue_info_line(key, v.view());
      }
    });
  } else if (command == "II") {
    info([&] {
      char time[5] = {};
      encode_value(sensor_ms(now_ns_), 4, time);
      queue_info_line("MODL", sensor_.model);
      queue_info_line("LASR", laser_on_ ? "ON" : "OFF");
      queue_info_line("SCSP", "2400");
      queue_info_line("MESM", "Measuring by Normal Mode");
      queue_info_line("SBPS", "Ethernet 100 [Mbps]");
      queue_info_line("TIME", std::string_view(time, 4));
      queue_info_line("STAT", "sensor is working normally");
    });
  } else if (command == "BM") {
    reply_status(line, laser_on_ ? "02" : "00");
    laser_on_ = true;
  } else if (command == "TM0" || command == "TM2") {
    const bool enter = command == "TM0";
    reply_status(line, time_mode_ == enter ? (enter ? "02" : "03") : "00");
    time_mode_ = enter;
  } else if (command == "TM1") {
    if (!time_mode_) {
      reply_status(line, "04");
      return;
    }
    queue_header(line, "00");
    char time[4];
    encode_value(sensor_ms(now_ns_), 4, time);
    queue_line_with_checksum(std::string_view(time, 4));
    queue("\n");
  } else if (command.size() >= 2 &&
             (command.substr(0, 2) == "MD" || command.substr(0, 2) == "ME" ||
              command.substr(0, 2) == "GD" || command.substr(0, 2) == "GE")) {
    const bool stream = command[0] == 'M';
    std::uint32_t start = 0, end = 0, cluster = 0, skip = 0, count = 0;
    if (command.size() != (stream ? 15u : 12u) || !digits(command.substr(2, 4), start)) {
      reply_status(line, "01");
      return;
    }
    if (!digits(command.substr(6, 4), end)) return reply_status(line, "02");
    if (!digits(command.substr(10, 2), cluster)) return reply_status(line, "03");
    if (stream && !digits(command.substr(12, 1), skip)) return reply_status(line, "06");
    if (stream && !digits(command.substr(13, 2), count)) return reply_status(line, "07");
    if (end > sensor_.last_step || start < sensor_.first_step) return reply_status(line, "04");
    if (end < start) return reply_status(line, "05");
    ScanRequest request;
    request.start_step = static_cast<std::uint16_t>(start);
    request.end_step = static_cast<std::uint16_t>(end);
    request.cluster = static_cast<std::uint8_t>(cluster == 0 ? 1 : cluster);
    request.with_intensity = command[1] == 'E';
    if (!stream) {
      if (!laser_on_) return reply_status(line, "10");
      if (!has_scan_) return reply_status(line, "60");  // no measurement yet
      queue_scan(last_scan_, line, request, "00");      // a Gx reply's status (SCIP 2.0)
      return;
    }
    reply_status(line, "00");
    laser_on_ = true;
    streaming_ = true;
    stream_request_ = request;
    stream_skip_ = skip;
    skip_left_ = 0;
    stream_remaining_ = count;
    stream_echo_.assign(line);
  } else {
    reply_status(line, "0E");  // not a command this sensor knows
  }
}

double ScipEmulator::seconds_after_first_beam(std::uint32_t step) const {
  return (static_cast<double>(step) - sensor_.first_step) / sensor_.resolution * 60.0 /
         sensor_.scan_rpm;
}

void ScipEmulator::publish(const hal::LidarScan& scan) {
  last_scan_ = scan;
  has_scan_ = true;
  scan_pending_ = streaming_;
  const std::uint32_t last = streaming_ ? stream_request_.end_step : sensor_.last_step;
  pending_due_ns_ = scan.stamp_ns + static_cast<hal::TimeNs>(seconds_after_first_beam(last) * 1e9);
}

void ScipEmulator::stream_scan(const hal::LidarScan& scan) {
  if (!streaming_ || stalled_ || client_fd_ < 0) return;
  if (skip_left_ > 0) {
    --skip_left_;
    return;
  }
  skip_left_ = stream_skip_;
  if (!failure_status_.empty()) {
    reply_status(stream_echo_.view(), failure_status_.view());
    failure_status_.assign("");
    streaming_ = false;  // a sensor in trouble stops measuring
    return;
  }
  // The echo counts down the scans still to come (nn, characters 13 and 14); "00" stays for
  // continuous streaming.
  hal::FixedString<48> echo;
  echo.assign(stream_echo_.view());
  if (stream_remaining_ > 0) {
    --stream_remaining_;
    const std::string_view e = stream_echo_.view();
    echo.format("%.*s%02u%.*s", 13, e.data(), stream_remaining_, static_cast<int>(e.size() - 15),
                e.data() + 15);
    if (stream_remaining_ == 0) streaming_ = false;
  }
  queue_scan(scan, echo.view(), stream_request_, "99");  // streamed Mx data's status
}

void ScipEmulator::queue_scan(const hal::LidarScan& scan, std::string_view echo,
                              const ScanRequest& request, std::string_view status) {
  const std::uint32_t width = request.with_intensity ? 6 : 3;
  const std::size_t size_estimate = 64 + request.value_count() * width * 66 / 64;
  if (out_size_ + size_estimate > out_.size()) {
    ++counters_.scans_dropped;  // the client is not reading: the sensor does not wait for it
    return;
  }
  queue_header(echo, status);
  // The timestamp is the time the beam pointing straight back passed, before the first step.
  const double back_step = sensor_.front_step - sensor_.resolution / 2.0;
  const double back_s =
      -(sensor_.first_step - back_step) / sensor_.resolution * 60.0 / sensor_.scan_rpm;
  char stamp[4];
  encode_value(sensor_ms(scan.stamp_ns + static_cast<hal::TimeNs>(back_s * 1e9)), 4, stamp);
  queue_line_with_checksum(std::string_view(stamp, 4));

  std::array<char, 64> line{};
  std::size_t used = 0;
  bool first_line = true;
  const auto emit = [&](const char* chars, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      line[used++] = chars[i];
      if (used == line.size()) {
        const std::string_view payload(line.data(), used);
        char sum = checksum_of(payload);
        if (first_line && corrupt_next_) sum = static_cast<char>(sum == '0' ? '1' : '0');
        first_line = false;
        queue(payload);
        queue(std::string_view(&sum, 1));
        queue("\n");
        used = 0;
      }
    }
  };
  for (std::uint32_t step = request.start_step; step <= request.end_step; step += request.cluster) {
    std::uint32_t mm = 0, intensity = 0;
    for (std::uint32_t s = step; s < step + request.cluster && s <= request.end_step; ++s) {
      const std::uint32_t beam = s - sensor_.first_step;
      if (beam >= scan.beam_count || !scan.has_return(beam)) continue;
      const auto value = static_cast<std::uint32_t>(std::lround(scan.ranges_m[beam] * 1000.0f));
      if (mm == 0 || value < mm) {  // a cluster reports its nearest echo
        mm = value;
        intensity = static_cast<std::uint32_t>(scan.intensities[beam]);
      }
    }
    if (mm < sensor_.min_range_mm || mm > sensor_.max_range_mm) mm = kNoEchoCode;
    char chars[6];
    encode_value(mm, 3, chars);
    encode_value(std::min<std::uint32_t>(intensity, (1u << 18) - 1), 3, chars + 3);
    emit(chars, width);
  }
  if (used > 0) {
    const std::string_view payload(line.data(), used);
    char sum = checksum_of(payload);
    if (first_line && corrupt_next_) sum = static_cast<char>(sum == '0' ? '1' : '0');
    queue(payload);
    queue(std::string_view(&sum, 1));
    queue("\n");
  }
  corrupt_next_ = corrupt_every_;
  queue("\n");
  ++counters_.scans_sent;
}

void ScipEmulator::queue_header(std::string_view echo, std::string_view status) {
  queue(echo);
  queue("\n");
  queue_line_with_checksum(status);
}

void ScipEmulator::reply_status(std::string_view echo, std::string_view status) {
  queue_header(echo, status);
  queue("\n");
}

void ScipEmulator::queue_line_with_checksum(std::string_view payload) {
  queue(payload);
  const char sum = checksum_of(payload);
  queue(std::string_view(&sum, 1));
  queue("\n");
}

void ScipEmulator::queue_info_line(std::string_view key, std::string_view value) {
  hal::FixedString<96> kv;
  kv.format("%.*s:%.*s", static_cast<int>(key.size()), key.data(), static_cast<int>(value.size()),
            value.data());
  queue(kv.view());
  const char sum = checksum_of(kv.view());
  const char tail[3] = {';', sum, '\n'};
  queue(std::string_view(tail, 3));
}

void ScipEmulator::queue(std::string_view bytes) {
  const std::size_t n = std::min(bytes.size(), out_.size() - out_size_);
  std::memcpy(out_.data() + out_size_, bytes.data(), n);
  out_size_ += n;
}

void ScipEmulator::flush() {
  if (client_fd_ < 0 || out_size_ == 0) return;
  const std::size_t n =
      write_chunk_ > 0 ? std::min<std::size_t>(write_chunk_, out_size_) : out_size_;
  const ssize_t sent = ::send(client_fd_, out_.data(), n, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (sent < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK) drop_connection();
    return;
  }
  std::memmove(out_.data(), out_.data() + sent, out_size_ - static_cast<std::size_t>(sent));
  out_size_ -= static_cast<std::size_t>(sent);
}

}  // namespace socnav::drivers::hokuyo
