#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstring>

#include "socnav/drivers/hokuyo/scip_codec.hpp"

namespace socnav::drivers::hokuyo {
namespace {

using hal::DeviceState;

// Codes for health's last_error_code that are not sensor statuses (those are 0..99).
constexpr std::int32_t kCodeChecksum = 1001;
constexpr std::int32_t kCodeMalformed = 1002;
constexpr std::int32_t kCodeTimeout = 1003;
constexpr std::int32_t kCodeConnection = 1004;
constexpr std::int32_t kCodeParameters = 1005;

std::int32_t status_number(std::string_view status) {
  std::int32_t n = 0;
  for (char c : status) n = n * 10 + (c >= '0' && c <= '9' ? c - '0' : 0);
  return n;
}

}  // namespace

const char* to_string(HokuyoLidar::Phase phase) {
  switch (phase) {
    case HokuyoLidar::Phase::kIdle:
      return "idle";
    case HokuyoLidar::Phase::kConnecting:
      return "connecting";
    case HokuyoLidar::Phase::kHandshake:
      return "handshake";
    case HokuyoLidar::Phase::kStreaming:
      return "streaming";
    case HokuyoLidar::Phase::kPaused:
      return "paused";
  }
  return "?";
}

hal::Status HokuyoLidar::init(const HokuyoConfig& config, const hal::Clock& clock) {
  const ScanRequest& r = config.request;
  if (r.end_step < r.start_step || r.cluster == 0 || r.cluster > 99 ||
      r.value_count() > hal::LidarScan::kMaxBeams || r.end_step > 9999) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "hokuyo: steps %u..%u in clusters of %u do not make a scan",
                            r.start_step, r.end_step, r.cluster);
  }
  if (!TcpClient::numeric_address(config.address)) {
    return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                            "hokuyo: address '%.*s' is not a numeric IPv4 address",
                            static_cast<int>(config.address.size()), config.address.data());
  }
  config_ = config;
  address_.assign(config.address);
  config_.address = address_.view();
  clock_ = &clock;
  stream_command_.format("%s%04u%04u%02u000", r.with_intensity ? "ME" : "MD", r.start_step,
                         r.end_step, r.cluster);
  phase_ = Phase::kIdle;
  health_ = hal::DeviceHealth{};
  return hal::Status::success();
}

void HokuyoLidar::shutdown() {
  if (link_.connected()) link_.send("QT\n");
  link_.close();
  phase_ = Phase::kIdle;
}

hal::ReadResult HokuyoLidar::read_latest(hal::LidarScan& out) {
  service();
  if (latest_is_new_) {
    out = latest_;
    latest_is_new_ = false;
    return hal::ReadResult::kNew;
  }
  return phase_ == Phase::kStreaming ? hal::ReadResult::kNoNewData : hal::ReadResult::kUnavailable;
}

void HokuyoLidar::service() {
  if (clock_ == nullptr) return;  // init() not called
  const hal::TimeNs now = clock_->now_ns();
  advance(now);
}

void HokuyoLidar::advance(hal::TimeNs now) {
  switch (phase_) {
    case Phase::kIdle:
      start_connecting(now);
      return;
    case Phase::kPaused:
      if (now >= retry_at_ns_) start_connecting(now);
      return;
    case Phase::kConnecting:
      switch (link_.poll_connect()) {
        case TcpClient::Progress::kConnected:
          ++counters_.connects;
          if (counters_.connects > 1) ++health_.reconnect_count;
          framer_.clear();
          phase_ = Phase::kHandshake;
          step_ = Step::kQuit;
          send_step(now);
          return;
        case TcpClient::Progress::kFailed:
          fail(DeviceState::kDisconnected, kCodeConnection, false, "connect %s:%u: %s",
               address_.c_str(), config_.port, link_.last_error_text());
          return;
        case TcpClient::Progress::kConnecting:
          if (now - phase_started_ns_ > config_.reply_timeout_ns) {
            ++counters_.timeouts;
            fail(DeviceState::kDisconnected, kCodeTimeout, false, "connect %s:%u: timed out",
                 address_.c_str(), config_.port);
          }
          return;
      }
      return;
    case Phase::kHandshake:
    case Phase::kStreaming:
      receive();
      break;
  }
  if (phase_ == Phase::kHandshake && now - step_sent_ns_ > config_.reply_timeout_ns) {
    ++counters_.timeouts;
    fail(DeviceState::kDisconnected, kCodeTimeout, false, "no reply to a command in %.1f s",
         hal::ns_to_s(config_.reply_timeout_ns));
  } else if (phase_ == Phase::kStreaming) {
    const hal::TimeNs silent = now - last_scan_ns_;
    if (silent > config_.reply_timeout_ns) {
      ++counters_.timeouts;
      fail(DeviceState::kStale, kCodeTimeout, false, "no scan for %.1f s", hal::ns_to_s(silent));
    } else if (silent > config_.stale_after_ns && health_.state == DeviceState::kOk) {
      health_.state = DeviceState::kStale;
    }
  }
}

void HokuyoLidar::start_connecting(hal::TimeNs now) {
  phase_started_ns_ = now;
  if (auto s = link_.start_connect(address_.view(), config_.port); !s) {
    fail(DeviceState::kDisconnected, kCodeConnection, false, "%s", s.error().message.c_str());
    return;
  }
  phase_ = Phase::kConnecting;  // the next service() sees whether it completed
}

void HokuyoLidar::send_step(hal::TimeNs now) {
  const char* text = "";
  switch (step_) {
    case Step::kQuit:
      text = "QT";
      break;
    case Step::kScip2:
      text = "SCIP2.0";
      break;
    case Step::kVersion:
      text = "VV";
      break;
    case Step::kParameters:
      text = "PP";
      break;
    case Step::kState:
      text = "II";
      break;
    case Step::kTimeEnter:
      text = "TM0";
      break;
    case Step::kTimeRead:
      text = "TM1";
      break;
    case Step::kTimeLeave:
      text = "TM2";
      break;
    case Step::kStream:
      text = stream_command_.c_str();
      break;
  }
  hal::FixedString<40> line;
  line.format("%s\n", text);
  // Stamped as it leaves (a later step in the same service call is sent later than `now`).
  step_sent_ns_ = std::max(now, clock_->now_ns());
  if (!link_.send(line.view())) {
    fail(DeviceState::kDisconnected, kCodeConnection, false, "send %s: %s", text,
         link_.last_error_text());
  }
}

void HokuyoLidar::receive() {
  // Bounded: a cycle takes at most this many reads (each up to the framer's free space).
  for (int reads = 0; reads < 32 && (phase_ == Phase::kHandshake || phase_ == Phase::kStreaming);
       ++reads) {
    const std::span<char> space = framer_.receive_space();
    const long n = link_.read_available(space);
    if (n < 0) {
      fail(DeviceState::kDisconnected, kCodeConnection, false, "connection lost: %s",
           link_.last_error_text());
      return;
    }
    if (n == 0) break;
    // The replies in these bytes arrived now, not when the service call began: the TM round
    // trip and the scans' clock mapping are measured to the read that brought them.
    const hal::TimeNs arrived = clock_->now_ns();
    framer_.commit(static_cast<std::size_t>(n));
    std::string_view block;
    while (phase_ != Phase::kPaused && framer_.next(block)) handle_reply(block, arrived);
  }
}

void HokuyoLidar::handle_reply(std::string_view block, hal::TimeNs now) {
  ScipReply reply;
  if (parse_reply(block, reply) != ReplyParse::kOk) {
    ++counters_.malformed_frames;
    ++health_.error_count;
    return;
  }
  if (phase_ == Phase::kHandshake) {
    handle_handshake(reply, now);
  } else {
    handle_stream(reply, now);
  }
}

void HokuyoLidar::handle_handshake(const ScipReply& reply, hal::TimeNs now) {
  const std::string_view expected[] = {
      "QT", "SCIP2.0", "VV", "PP", "II", "TM0", "TM1", "TM2", stream_command_.view()};
  if (reply.echo_command() != expected[static_cast<int>(step_)]) return;  // leftovers: drained
  const auto status_fault = [&](const char* what) {
    ++counters_.status_errors;
    const std::int32_t code = status_number(reply.status);
    fail(DeviceState::kFault, code, code >= 50, "%s: status '%.*s'", what,
         static_cast<int>(reply.status.size()), reply.status.data());
  };
  switch (step_) {
    case Step::kQuit:
    case Step::kScip2:  // a SCIP 2.0 sensor may answer either way
      break;
    case Step::kVersion:
      if (auto s = parse_version(reply, version_); !s) {
        fail(DeviceState::kFault, kCodeParameters, false, "%s", s.error().message.c_str());
        return;
      }
      break;
    case Step::kParameters: {
      if (auto s = parse_parameters(reply, parameters_); !s) {
        fail(DeviceState::kFault, kCodeParameters, false, "%s", s.error().message.c_str());
        return;
      }
      const ScanRequest& r = config_.request;
      if (r.start_step < parameters_.first_step || r.end_step > parameters_.last_step) {
        fail(DeviceState::kFault, kCodeParameters, false,
             "steps %u..%u asked, the sensor measures %u..%u", r.start_step, r.end_step,
             parameters_.first_step, parameters_.last_step);
        return;
      }
      break;
    }
    case Step::kState:
      (void)parse_state(reply, state_);  // informative only
      break;
    case Step::kTimeEnter:
    case Step::kTimeLeave:
      if (!reply.status_is("00") && !reply.status_is(step_ == Step::kTimeEnter ? "02" : "03")) {
        status_fault(step_ == Step::kTimeEnter ? "TM0" : "TM2");
        return;
      }
      break;
    case Step::kTimeRead: {
      std::uint32_t sensor_ms = 0;
      if (!reply.status_is("00") || reply.line_count < 1 || reply.lines[0].size() != 5 ||
          !line_checksum_ok(reply.lines[0]) ||
          !decode_value(reply.lines[0].substr(0, 4), sensor_ms)) {
        status_fault("TM1");
        return;
      }
      clock_sync_.add_sync_sample(step_sent_ns_, now, sensor_ms);
      if (++sync_done_ < config_.time_sync_exchanges) {
        send_step(now);  // another exchange: the shortest round trip wins
        return;
      }
      break;
    }
    case Step::kStream:
      if (!reply.status_is("00")) {
        status_fault(stream_command_.c_str());
        return;
      }
      phase_ = Phase::kStreaming;
      last_scan_ns_ = now;
      bad_in_a_row_ = 0;
      have_last_stamp_ = false;
      return;
  }
  if (step_ == Step::kTimeEnter) {
    clock_sync_.reset();
    sync_done_ = 0;
  }
  step_ = static_cast<Step>(static_cast<int>(step_) + 1);
  send_step(now);
}

void HokuyoLidar::handle_stream(const ScipReply& reply, hal::TimeNs now) {
  ScanEcho echo;
  if (!parse_scan_echo(reply.echo, echo)) return;  // not ours (a late reply to something else)
  if (reply.status_is("00")) return;               // the acknowledgement
  const auto bad_frame = [&](std::int32_t code) {
    ++health_.error_count;
    health_.last_error_code = code;
    health_.state = DeviceState::kFault;
    if (++bad_in_a_row_ >= config_.bad_frames_before_reconnect) {
      fail(DeviceState::kFault, code, false, "%u bad scans in a row", bad_in_a_row_);
    }
  };
  if (!reply.status_is("99")) {
    if (!reply.status_checksum_ok) {
      ++counters_.checksum_errors;
      bad_frame(kCodeChecksum);
      return;
    }
    ++counters_.status_errors;
    const std::int32_t code = status_number(reply.status);
    fail(DeviceState::kFault, code, code >= 50, "streaming: status '%.*s'",
         static_cast<int>(reply.status.size()), reply.status.data());
    return;
  }
  std::uint32_t bad_line = 0;
  const ScanDecode result = decode_scan(reply, config_.request, decoded_, bad_line);
  if (result != ScanDecode::kOk) {
    if (result == ScanDecode::kChecksum) {
      ++counters_.checksum_errors;
    } else {
      ++counters_.malformed_frames;
    }
    last_error_.format("scan: %s (line %u)", to_string(result), bad_line);
    bad_frame(result == ScanDecode::kChecksum ? kCodeChecksum : kCodeMalformed);
    return;
  }
  bad_in_a_row_ = 0;
  publish(decoded_, now);
}

void HokuyoLidar::publish(const DecodedScan& scan, hal::TimeNs now) {
  const SensorParameters& p = parameters_;
  const ScanRequest& r = config_.request;
  const double period_s = p.scan_period_s() > 0.0 ? p.scan_period_s() : 0.025;
  // The stamp belongs to the beam pointing straight back; the first step comes later by its
  // angular distance from there.
  const double back_step = static_cast<double>(p.front_step) - p.resolution / 2.0;
  const double first_beam_s = (r.start_step - back_step) / p.resolution * period_s;
  const double last_beam_s = (r.end_step - back_step) / p.resolution * period_s;
  latest_.stamp_ns =
      clock_sync_.to_host(scan.timestamp_ms, now - static_cast<hal::TimeNs>(last_beam_s * 1e9)) +
      static_cast<hal::TimeNs>(first_beam_s * 1e9);
  std::uint32_t advance = 1;
  if (have_last_stamp_) {
    const std::uint32_t gap_ms = (scan.timestamp_ms - last_stamp_ms_) & (SensorClock::kWrap - 1);
    advance = std::max<std::uint32_t>(
        1, static_cast<std::uint32_t>(std::lround(gap_ms / (period_s * 1e3))));
    counters_.missed_scans += advance - 1;
  }
  have_last_stamp_ = true;
  last_stamp_ms_ = scan.timestamp_ms;
  latest_.sequence += advance;
  latest_.beam_count = scan.count;
  latest_.angle_min_rad = static_cast<float>(p.step_angle_rad(r.start_step));
  latest_.angle_increment_rad = static_cast<float>(p.step_angle_rad(p.front_step + r.cluster) -
                                                   p.step_angle_rad(p.front_step));
  latest_.range_min_m = static_cast<float>(p.min_range_mm * 1e-3);
  latest_.range_max_m = static_cast<float>(p.max_range_mm * 1e-3);
  latest_.scan_period_s = static_cast<float>(period_s);
  for (std::uint32_t i = 0; i < scan.count; ++i) {
    const std::uint32_t mm = scan.range_mm[i];
    // Values below DMIN are the sensor's error codes (no echo, too near, ...).
    latest_.ranges_m[i] = mm < p.min_range_mm || mm > p.max_range_mm
                              ? hal::LidarScan::kNoReturn
                              : static_cast<float>(mm * 1e-3);
    latest_.intensities[i] = static_cast<float>(scan.intensity[i]);
  }
  latest_is_new_ = true;
  last_scan_ns_ = now;
  ++counters_.scans;
  health_.state = DeviceState::kOk;
}

void HokuyoLidar::fail(DeviceState state, std::int32_t code, bool hardware, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  last_error_.vformat(fmt, args);
  va_end(args);
  health_.state = state;
  health_.last_error_code = code;
  ++health_.error_count;
  if (link_.connected()) {
    (void)link_.send("QT\n");
    if (hardware) (void)link_.send("RS\n");
  }
  link_.close();
  framer_.clear();
  phase_ = Phase::kPaused;
  retry_at_ns_ = (clock_ != nullptr ? clock_->now_ns() : 0) + config_.reconnect_pause_ns;
}

}  // namespace socnav::drivers::hokuyo
