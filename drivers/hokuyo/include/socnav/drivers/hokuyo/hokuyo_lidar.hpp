#pragma once
// The Hokuyo UST-20LX (any SCIP 2.0 sensor over Ethernet) as a hal::Lidar. One state machine,
// advanced by service() (read_latest() calls it once a cycle), that never waits:
//   connect -> QT (stop whatever the sensor still streams; its leftovers are drained) -> SCIP2.0
//   -> VV -> PP (the scan geometry) -> II -> TM0, TM1 x n, TM2 (clock offset) -> MD/ME streaming,
// each command with a reply timeout. Scans are framed across partial reads, checked line by line,
// and the latest complete one is kept for the loop. A checksum error or a bad frame drops that
// scan and counts; a run of them, a status error, a silent sensor or a lost connection closes the
// link (QT, and RS after a hardware error), waits a pause and starts again. Health says which.
#include <cstdint>
#include <string_view>

#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/sensor_clock.hpp"
#include "socnav/drivers/hokuyo/sensor_info.hpp"
#include "socnav/drivers/hokuyo/tcp_client.hpp"
#include "socnav/hal/clock.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/lidar.hpp"

namespace socnav::drivers::hokuyo {

struct HokuyoConfig {
  std::string_view address = "192.168.0.10";  // copied at init
  std::uint16_t port = 10940;
  ScanRequest request;  // steps 0..1080, no clustering, ranges only (MD)
  hal::TimeNs reply_timeout_ns = 1 * hal::kNsPerS;   // per command, and between scans
  hal::TimeNs stale_after_ns = 200 * hal::kNsPerMs;  // no scan for this long: stale
  hal::TimeNs reconnect_pause_ns = 1 * hal::kNsPerS;
  std::uint32_t time_sync_exchanges = 5;
  std::uint32_t bad_frames_before_reconnect = 10;  // in a row
};

struct HokuyoCounters {
  std::uint64_t scans = 0;         // good scans published
  std::uint64_t missed_scans = 0;  // gaps in the sensor's timestamps
  std::uint64_t checksum_errors = 0;
  std::uint64_t malformed_frames = 0;
  std::uint64_t status_errors = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t connects = 0;
};

class HokuyoLidar final : public hal::Lidar {
 public:
  enum class Phase : std::uint8_t { kIdle, kConnecting, kHandshake, kStreaming, kPaused };

  HokuyoLidar() = default;
  HokuyoLidar(const HokuyoLidar&) = delete;
  HokuyoLidar& operator=(const HokuyoLidar&) = delete;
  ~HokuyoLidar() override { shutdown(); }

  // Checks the configuration; the first service() starts connecting.
  hal::Status init(const HokuyoConfig& config, const hal::Clock& clock);
  // Advances the link by what has arrived; never waits.
  void service();
  hal::ReadResult read_latest(hal::LidarScan& out) override;
  hal::DeviceHealth health() const override { return health_; }
  // Stops the stream (QT) and closes the link.
  void shutdown();

  Phase phase() const { return phase_; }
  bool streaming() const { return phase_ == Phase::kStreaming; }
  const SensorVersion& version() const { return version_; }
  const SensorParameters& parameters() const { return parameters_; }
  const SensorState& sensor_state() const { return state_; }
  const SensorClock& sensor_clock() const { return clock_sync_; }
  const HokuyoCounters& counters() const { return counters_; }
  // What went wrong last, for the log ("" if nothing).
  std::string_view last_error() const { return last_error_.view(); }

 private:
  enum class Step : std::uint8_t {
    kQuit,
    kScip2,
    kVersion,
    kParameters,
    kState,
    kTimeEnter,
    kTimeRead,
    kTimeLeave,
    kStream,
  };

  void start_connecting(hal::TimeNs now);
  void send_step(hal::TimeNs now);
  void advance(hal::TimeNs now);
  void receive();
  void handle_reply(std::string_view block, hal::TimeNs now);
  void handle_handshake(const ScipReply& reply, hal::TimeNs now);
  void handle_stream(const ScipReply& reply, hal::TimeNs now);
  void publish(const DecodedScan& scan, hal::TimeNs now);
  // Closes the link and waits a pause before reconnecting. `hardware` also resets the sensor.
  void fail(hal::DeviceState state, std::int32_t code, bool hardware, const char* fmt, ...)
      __attribute__((format(printf, 5, 6)));

  HokuyoConfig config_;
  hal::FixedString<64> address_;
  const hal::Clock* clock_ = nullptr;
  TcpClient link_;
  ReplyFramer framer_;
  SensorClock clock_sync_;
  SensorVersion version_;
  SensorParameters parameters_;
  SensorState state_;
  HokuyoCounters counters_;
  hal::DeviceHealth health_;
  hal::FixedString<160> last_error_;
  hal::FixedString<32> stream_command_;  // "MD0000108001000"

  Phase phase_ = Phase::kIdle;
  Step step_ = Step::kQuit;
  hal::TimeNs phase_started_ns_ = 0;
  hal::TimeNs step_sent_ns_ = 0;
  hal::TimeNs retry_at_ns_ = 0;
  hal::TimeNs last_scan_ns_ = 0;
  std::uint32_t sync_done_ = 0;
  std::uint32_t bad_in_a_row_ = 0;
  bool have_last_stamp_ = false;
  std::uint32_t last_stamp_ms_ = 0;

  DecodedScan decoded_;
  hal::LidarScan latest_;
  bool latest_is_new_ = false;
};

const char* to_string(HokuyoLidar::Phase phase);

}  // namespace socnav::drivers::hokuyo
