// The real driver against the SCIP emulator over loopback TCP, on a virtual clock: the handshake,
// streaming, time mapping, and each injected fault leading to its health state and recovery.
#include "socnav/drivers/hokuyo/hokuyo_lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "socnav/drivers/hokuyo/reply_framer.hpp"
#include "socnav/drivers/hokuyo/scip_emulator.hpp"
#include "socnav/drivers/hokuyo/scip_scan.hpp"
#include "socnav/drivers/hokuyo/tcp_client.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/hal/sim/virtual_clock.hpp"

namespace socnav::drivers::hokuyo {
namespace {

using hal::DeviceState;

class HokuyoLidarTest : public ::testing::Test {
 protected:
  void SetUp() override {
    clock_.reset(5 * hal::kNsPerS);
    ASSERT_TRUE(emulator_->start(sensor_, clock_.now_ns()));
    config_.address = "127.0.0.1";
    config_.port = emulator_->port();
    ASSERT_TRUE(lidar_->init(config_, clock_));
  }

  // A scan whose beam i reads 1 m + i mm, its first beam taken now.
  hal::LidarScan scan_now() {
    hal::LidarScan scan;
    scan.stamp_ns = clock_.now_ns();
    scan.beam_count = 1081;
    scan.range_min_m = 0.02f;
    scan.range_max_m = 60.0f;
    for (std::uint32_t i = 0; i < scan.beam_count; ++i) scan.ranges_m[i] = 1.0f + 0.001f * i;
    scan.ranges_m[7] = hal::LidarScan::kNoReturn;
    return scan;
  }

  // Runs `ms` of time in 1 ms ticks: the sensor publishes every 25 ms, both sides are serviced.
  void run_ms(int ms) {
    for (int t = 0; t < ms; ++t) {
      clock_.advance(hal::kNsPerMs);
      if (clock_.now_ns() % (25 * hal::kNsPerMs) == 0) emulator_->publish(scan_now());
      emulator_->service(clock_.now_ns());
      lidar_->service();
      emulator_->service(clock_.now_ns());
    }
  }

  hal::sim::VirtualClock clock_;
  EmulatedSensor sensor_;
  HokuyoConfig config_;
  std::unique_ptr<ScipEmulator> emulator_ = std::make_unique<ScipEmulator>();
  std::unique_ptr<HokuyoLidar> lidar_ = std::make_unique<HokuyoLidar>();
  hal::LidarScan out_;
};

TEST_F(HokuyoLidarTest, HandshakesAndStreamsScans) {
  run_ms(200);
  ASSERT_TRUE(lidar_->streaming()) << lidar_->last_error();
  EXPECT_EQ(lidar_->version().product, "UST-20LX");
  EXPECT_EQ(lidar_->parameters().resolution, 1440u);
  EXPECT_EQ(lidar_->sensor_state().status, "sensor is working normally");
  ASSERT_EQ(lidar_->read_latest(out_), hal::ReadResult::kNew);
  EXPECT_EQ(lidar_->read_latest(out_), hal::ReadResult::kNoNewData);
  EXPECT_EQ(out_.beam_count, 1081u);
  EXPECT_FLOAT_EQ(out_.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(out_.ranges_m[1080], 2.080f);
  EXPECT_EQ(out_.ranges_m[7], hal::LidarScan::kNoReturn);
  EXPECT_NEAR(out_.angle_min_rad, -135.0 * M_PI / 180.0, 1e-5);
  EXPECT_NEAR(out_.angle_increment_rad, 0.25 * M_PI / 180.0, 1e-7);
  EXPECT_FLOAT_EQ(out_.scan_period_s, 0.025f);
  EXPECT_TRUE(lidar_->health().ok());
  EXPECT_EQ(lidar_->counters().checksum_errors, 0u);
}

TEST_F(HokuyoLidarTest, MapsTheSensorClockToHostTimeAcrossItsWrap) {
  sensor_.clock_start_ms = SensorClock::kWrap - 3000;  // wraps 3 s after start
  ASSERT_TRUE(emulator_->start(sensor_, clock_.now_ns(), emulator_->port()));
  std::uint32_t previous_sequence = 0;
  for (int second = 0; second < 8; ++second) {
    run_ms(1000);
    ASSERT_EQ(lidar_->read_latest(out_), hal::ReadResult::kNew) << lidar_->last_error();
    // The newest scan is the last one finished (its last step 18.75 ms after its first beam);
    // its first beam's time comes back to within the clocks' millisecond resolution.
    const hal::TimeNs period = 25 * hal::kNsPerMs;
    const hal::TimeNs finished = clock_.now_ns() - 18'750'000;
    const hal::TimeNs taken = finished - (finished % period);
    EXPECT_NEAR(static_cast<double>(out_.stamp_ns - taken) / hal::kNsPerMs, 0.0, 1.5) << second;
    if (second > 0) {
      EXPECT_EQ(out_.sequence - previous_sequence, 40u);  // no scan lost
    }
    previous_sequence = out_.sequence;
  }
  EXPECT_EQ(lidar_->sensor_clock().wraps(), 1u);
  EXPECT_EQ(lidar_->counters().missed_scans, 0u);
}

TEST_F(HokuyoLidarTest, ReassemblesRepliesSplitIntoSmallWrites) {
  emulator_->set_write_chunk(7);  // every reply arrives 7 bytes per service
  run_ms(3000);
  ASSERT_TRUE(lidar_->streaming()) << lidar_->last_error();
  EXPECT_EQ(lidar_->read_latest(out_), hal::ReadResult::kNew);
  EXPECT_FLOAT_EQ(out_.ranges_m[1080], 2.080f);
  EXPECT_EQ(lidar_->counters().malformed_frames, 0u);
}

TEST_F(HokuyoLidarTest, DropsACorruptedScanAndKeepsTheGoodOnes) {
  run_ms(200);
  const std::uint64_t before = lidar_->counters().scans;
  emulator_->corrupt_next_scan();
  run_ms(30);
  EXPECT_EQ(lidar_->counters().checksum_errors, 1u);
  EXPECT_EQ(lidar_->health().state, DeviceState::kFault);
  EXPECT_GE(lidar_->health().error_count, 1u);
  run_ms(100);  // the next good scans
  EXPECT_EQ(lidar_->health().state, DeviceState::kOk);
  EXPECT_EQ(lidar_->counters().scans, before + 4);  // 5 published, the corrupted one dropped
  EXPECT_EQ(lidar_->counters().missed_scans, 1u);   // the gap it left is seen
  EXPECT_TRUE(lidar_->streaming());
}

TEST_F(HokuyoLidarTest, ReconnectsAfterTheConnectionDrops) {
  run_ms(200);
  emulator_->drop_connection();
  run_ms(50);
  EXPECT_EQ(lidar_->health().state, DeviceState::kDisconnected);
  // An orderly close is said as one, not as a reset.
  EXPECT_NE(lidar_->last_error().find("the peer closed the connection"), std::string_view::npos)
      << lidar_->last_error();
  EXPECT_EQ(lidar_->read_latest(out_), hal::ReadResult::kNew);  // the last scan before the drop
  EXPECT_EQ(lidar_->read_latest(out_), hal::ReadResult::kUnavailable);
  run_ms(static_cast<int>(config_.reconnect_pause_ns / hal::kNsPerMs) + 300);
  EXPECT_TRUE(lidar_->streaming()) << lidar_->last_error();
  EXPECT_EQ(lidar_->health().state, DeviceState::kOk);
  EXPECT_EQ(lidar_->health().reconnect_count, 1u);
  EXPECT_EQ(emulator_->counters().connections, 2u);
}

// SCIP 2.0 answers a single-scan GD with status 00 (99 is for data streamed after MD/ME), and the
// scan decodes as the request asked.
TEST(ScipEmulator, AnswersGdWithStatusZeroAndTheScan) {
  hal::sim::VirtualClock clock;
  clock.reset(hal::kNsPerS);
  auto emulator = std::make_unique<ScipEmulator>();
  ASSERT_TRUE(emulator->start(EmulatedSensor{}, clock.now_ns()));
  TcpClient client;
  ASSERT_TRUE(client.start_connect("127.0.0.1", emulator->port()));
  auto framer = std::make_unique<ReplyFramer>();
  std::string_view block;
  const auto exchange = [&](std::string_view command) {
    for (int i = 0; i < 50 && client.poll_connect() != TcpClient::Progress::kConnected; ++i) {
      emulator->service(clock.now_ns());
    }
    EXPECT_TRUE(client.send(command));
    for (int i = 0; i < 200; ++i) {
      emulator->service(clock.now_ns());
      const std::span<char> space = framer->receive_space();
      const long n = client.read_available(space);
      if (n > 0) framer->commit(static_cast<std::size_t>(n));
      if (framer->next(block)) return true;
    }
    return false;
  };
  ASSERT_TRUE(exchange("BM\n"));
  hal::LidarScan scan;
  scan.stamp_ns = clock.now_ns();
  scan.beam_count = 1081;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 60.0f;
  for (std::uint32_t i = 0; i < scan.beam_count; ++i) scan.ranges_m[i] = 2.0f;
  emulator->publish(scan);
  ASSERT_TRUE(exchange("GD0000108000\n"));
  ScipReply reply;
  ASSERT_EQ(parse_reply(block, reply), ReplyParse::kOk);
  EXPECT_EQ(reply.status, "00");
  ScanEcho echo;
  ASSERT_TRUE(parse_scan_echo(reply.echo, echo));
  auto decoded = std::make_unique<DecodedScan>();
  std::uint32_t bad_line = 0;
  ASSERT_EQ(decode_scan(reply, echo.request, *decoded, bad_line), ScanDecode::kOk);
  EXPECT_EQ(decoded->count, 1081u);
  EXPECT_EQ(decoded->range_mm[540], 2000u);
}

TEST_F(HokuyoLidarTest, AStalledSensorGoesStaleThenIsReconnected) {
  run_ms(200);
  emulator_->set_stalled(true);
  run_ms(300);
  EXPECT_EQ(lidar_->health().state, DeviceState::kStale);
  EXPECT_TRUE(lidar_->streaming());
  run_ms(800);  // past the reply timeout: the link is closed and opened again
  EXPECT_FALSE(lidar_->streaming());
  EXPECT_GE(lidar_->counters().timeouts, 1u);
  emulator_->set_stalled(false);
  run_ms(static_cast<int>(config_.reconnect_pause_ns / hal::kNsPerMs) + 300);
  EXPECT_TRUE(lidar_->streaming()) << lidar_->last_error();
  EXPECT_EQ(lidar_->health().state, DeviceState::kOk);
}

TEST_F(HokuyoLidarTest, AHardwareStatusErrorIsAFaultAndTheSensorIsReset) {
  run_ms(200);
  emulator_->fail_next_scan_with_status("52");
  run_ms(30);
  EXPECT_EQ(lidar_->health().state, DeviceState::kFault);
  EXPECT_EQ(lidar_->health().last_error_code, 52);
  EXPECT_EQ(lidar_->counters().status_errors, 1u);
  EXPECT_NE(lidar_->last_error().find("52"), std::string_view::npos);
  run_ms(static_cast<int>(config_.reconnect_pause_ns / hal::kNsPerMs) + 300);
  EXPECT_TRUE(lidar_->streaming()) << lidar_->last_error();
}

TEST_F(HokuyoLidarTest, NoSensorIsADisconnectedDeviceNotACrash) {
  emulator_->stop();
  run_ms(100);
  EXPECT_EQ(lidar_->health().state, DeviceState::kDisconnected);
  EXPECT_EQ(lidar_->read_latest(out_), hal::ReadResult::kUnavailable);
  EXPECT_FALSE(lidar_->last_error().empty());
}

TEST_F(HokuyoLidarTest, RejectsARequestOutsideTheSensorsSteps) {
  HokuyoConfig wide = config_;
  wide.request.end_step = 1200;
  HokuyoLidar other;
  EXPECT_FALSE(other.init(wide, clock_));  // more values than a scan holds
  wide.request.end_step = 1080;
  wide.request.start_step = 0;
  sensor_.last_step = 768;  // a smaller sensor: the PP reply says so
  ASSERT_TRUE(emulator_->start(sensor_, clock_.now_ns(), emulator_->port()));
  run_ms(200);
  EXPECT_EQ(lidar_->health().state, DeviceState::kFault);
  EXPECT_NE(lidar_->last_error().find("0..768"), std::string_view::npos) << lidar_->last_error();
  HokuyoConfig named = config_;
  named.address = "sensor.local";
  EXPECT_FALSE(other.init(named, clock_));
}

TEST_F(HokuyoLidarTest, StreamsWithoutTouchingTheHeap) {
  run_ms(200);
  ASSERT_TRUE(lidar_->streaming());
  const hal::alloc::Scope scope;
  run_ms(2000);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_GE(lidar_->counters().scans, 80u);
}

}  // namespace
}  // namespace socnav::drivers::hokuyo
