#pragma once
// A SCIP 2.0 sensor on a loopback TCP socket: the host-side stand-in for the UST-20LX that
// serves the simulated world's scans with the sensor's own framing, so the real driver runs end to
// end in tests and in socnav_sim. It answers QT, RS, SCIP2.0, VV, PP, II, BM, TM0/1/2, GD/GE and
// MD/ME (with the sensor's status codes for bad parameters), keeps a 24-bit millisecond clock,
// and injects the faults a real sensor shows: a corrupted checksum, replies split into small
// writes, a dropped connection, a stalled sensor, a hardware status error.
// Single-threaded: whoever steps the world calls service() and publish(); nothing waits.
#include <array>
#include <cstdint>
#include <string_view>

#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/lidar_scan.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::drivers::hokuyo {

struct EmulatedSensor {
  std::string_view model = "UST-20LX";
  std::string_view serial = "H0000001";
  std::uint32_t min_range_mm = 20;
  std::uint32_t max_range_mm = 60000;
  std::uint32_t resolution = 1440;
  std::uint32_t first_step = 0;
  std::uint32_t last_step = 1080;
  std::uint32_t front_step = 540;
  std::uint32_t scan_rpm = 2400;
  std::uint32_t clock_start_ms = 0;  // the counter's value at start(), to test its wrap
};

struct EmulatorCounters {
  std::uint64_t connections = 0;
  std::uint64_t commands = 0;
  std::uint64_t scans_sent = 0;
  std::uint64_t scans_dropped = 0;  // the client did not read fast enough
};

class ScipEmulator {
 public:
  ScipEmulator() = default;
  ScipEmulator(const ScipEmulator&) = delete;
  ScipEmulator& operator=(const ScipEmulator&) = delete;
  ~ScipEmulator() { stop(); }

  // Listens on 127.0.0.1:port (0: any free port, see port()).
  hal::Status start(const EmulatedSensor& sensor, hal::TimeNs now, std::uint16_t port = 0);
  void stop();
  std::uint16_t port() const { return port_; }

  // Accepts a client, answers its commands, sends what is queued.
  void service(hal::TimeNs now);
  // A scan the sensor is taking (beam i at step first_step + i; stamp_ns is its first beam's
  // time on the caller's clock). It is streamed, if the client asked for it, once service()
  // sees the time of its last requested step pass, as a real sensor sends a finished scan.
  void publish(const hal::LidarScan& scan);

  // Faults.
  void corrupt_next_scan() { corrupt_next_ = true; }
  void set_corrupting(bool every_scan) {  // each scan's checksum, until set off
    corrupt_every_ = corrupt_next_ = every_scan;
  }
  void set_write_chunk(std::uint32_t bytes) { write_chunk_ = bytes; }  // 0: all at once
  void set_stalled(bool stalled) { stalled_ = stalled; }
  void fail_next_scan_with_status(std::string_view two_digits) {
    failure_status_.assign(two_digits);
  }
  void drop_connection();

  bool client_connected() const { return client_fd_ >= 0; }
  bool streaming() const { return streaming_; }
  std::uint32_t sensor_ms(hal::TimeNs at) const;
  const EmulatorCounters& counters() const { return counters_; }

 private:
  void handle_command(std::string_view line);
  // The echo and status lines of a reply; reply_status() also ends it.
  void queue_header(std::string_view echo, std::string_view status);
  void reply_status(std::string_view echo, std::string_view status);
  void queue(std::string_view bytes);
  void queue_line_with_checksum(std::string_view payload);
  void queue_info_line(std::string_view key, std::string_view value);
  // `status`: "00" for a GD/GE reply, "99" for data streamed after MD/ME.
  void queue_scan(const hal::LidarScan& scan, std::string_view echo, const ScanRequest& request,
                  std::string_view status);
  void stream_scan(const hal::LidarScan& scan);
  // Seconds from the scan's first beam to a step.
  double seconds_after_first_beam(std::uint32_t step) const;
  void flush();

  EmulatedSensor sensor_;
  int listen_fd_ = -1;
  int client_fd_ = -1;
  std::uint16_t port_ = 0;
  hal::TimeNs start_ns_ = 0;
  hal::TimeNs now_ns_ = 0;
  std::uint32_t clock_base_ms_ = 0;

  std::array<char, 1024> in_{};
  std::size_t in_size_ = 0;
  std::array<char, 64 * 1024> out_{};
  std::size_t out_size_ = 0;

  bool laser_on_ = false;
  bool time_mode_ = false;
  bool streaming_ = false;
  ScanRequest stream_request_;
  std::uint32_t stream_skip_ = 0;
  std::uint32_t skip_left_ = 0;
  std::uint32_t stream_remaining_ = 0;  // 0: continuous
  hal::FixedString<48> stream_echo_;
  hal::LidarScan last_scan_;
  bool has_scan_ = false;
  bool scan_pending_ = false;  // last_scan_ is not streamed yet
  hal::TimeNs pending_due_ns_ = 0;

  bool corrupt_next_ = false;
  bool corrupt_every_ = false;
  bool stalled_ = false;
  std::uint32_t write_chunk_ = 0;
  hal::FixedString<4> failure_status_;
  EmulatorCounters counters_;
};

}  // namespace socnav::drivers::hokuyo
