#include "socnav/firmware/flight_recorder.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recorded_values.hpp"
#include "socnav/firmware/recording_triggers.hpp"
#include "socnav/firmware/supervisor.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {
namespace {

TEST(ByteCodec, VarintsComeBackForEverySizeAndSign) {
  const std::int64_t values[] = {0,
                                 1,
                                 -1,
                                 63,
                                 -64,
                                 64,
                                 -65,
                                 300,
                                 -300,
                                 1'000'000,
                                 123456789012345,
                                 std::numeric_limits<std::int64_t>::max(),
                                 std::numeric_limits<std::int64_t>::min()};
  std::vector<std::uint8_t> buffer(256);
  ByteWriter out(buffer);
  for (const std::int64_t v : values) out.varint(v);
  ASSERT_TRUE(out.ok());
  ByteReader in({buffer.data(), out.size()});
  for (const std::int64_t v : values) EXPECT_EQ(in.varint(), v);
  EXPECT_TRUE(in.ok());
  EXPECT_TRUE(in.at_end());
  // A small step of either sign takes one byte; the extremes ten.
  ByteWriter one(buffer);
  one.varint(-64);
  EXPECT_EQ(one.size(), 1u);
}

TEST(ByteCodec, AReaderPastItsEndStopsAndSaysSo) {
  const std::uint8_t bytes[] = {1, 2, 3};
  ByteReader in(bytes);
  EXPECT_EQ(in.u16(), 0x0201u);
  EXPECT_EQ(in.u32(), 0u);  // two bytes short
  EXPECT_FALSE(in.ok());
  EXPECT_EQ(in.u8(), 0u);  // and stays stopped
  // A varint that never ends is an error, not a loop.
  const std::uint8_t endless[12] = {0x80, 0x80, 0x80, 0x80, 0x80, 0x80,
                                    0x80, 0x80, 0x80, 0x80, 0x80, 0x01};
  ByteReader v(endless);
  (void)v.varint();
  EXPECT_FALSE(v.ok());
  // A writer out of room writes nothing past its end.
  std::uint8_t small[3] = {};
  ByteWriter out(small);
  out.u32(0xFFFFFFFF);
  EXPECT_FALSE(out.ok());
  EXPECT_EQ(out.size(), 0u);
}

TEST(RecordedEvents, AClockStepPastTheClocksRangeIsMalformedNotAnOverflow) {
  std::vector<std::uint8_t> buffer(64);
  ByteWriter out(buffer);
  out.u8(static_cast<std::uint8_t>(EventTag::kWorldClock));
  out.varint(1'000'000);
  out.u8(static_cast<std::uint8_t>(EventTag::kWorldClock));
  out.varint(std::numeric_limits<std::int64_t>::max());
  ASSERT_TRUE(out.ok());
  ByteReader in({buffer.data(), out.size()});
  ClockSteps clocks;
  RecordedEvent e;
  auto scan = std::make_unique<hal::LidarScan>();
  const char* what = nullptr;
  ASSERT_TRUE(read_event(in, clocks, e, *scan, what));
  EXPECT_EQ(e.time_ns, 1'000'000);
  EXPECT_FALSE(read_event(in, clocks, e, *scan, what));
  ASSERT_NE(what, nullptr);
  EXPECT_NE(std::string(what).find("clock"), std::string::npos) << what;
}

TEST(RecordedValues, AScanComesBackBitForBitWithoutIntensitiesWhenAllZero) {
  static hal::LidarScan scan, back;
  scan.stamp_ns = 123'456'789;
  scan.sequence = 42;
  scan.beam_count = hal::LidarScan::kMaxBeams;
  scan.angle_min_rad = -2.35619f;
  scan.angle_increment_rad = 0.00436332f;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 30.0f;
  scan.scan_period_s = 0.025f;
  for (std::uint32_t k = 0; k < scan.beam_count; ++k) scan.ranges_m[k] = 0.5f + 0.001f * k;
  scan.ranges_m[7] = hal::LidarScan::kNoReturn;
  std::vector<std::uint8_t> buffer(20'000);
  ByteWriter out(buffer);
  encode(out, scan);
  ASSERT_TRUE(out.ok());
  EXPECT_LT(out.size(), 4u * scan.beam_count + 64u);  // no intensities stored
  ByteReader in({buffer.data(), out.size()});
  ASSERT_TRUE(decode(in, back));
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.sequence, 42u);
  EXPECT_EQ(back.beam_count, scan.beam_count);
  EXPECT_EQ(back.ranges_m, scan.ranges_m);
  EXPECT_EQ(back.intensities, scan.intensities);
  // A beam count past the scan's capacity is refused, not copied.
  ByteWriter bad(buffer);
  bad.i64(0);
  bad.u32(0);
  bad.u32(hal::LidarScan::kMaxBeams + 1);
  ByteReader bad_in({buffer.data(), bad.size()});
  EXPECT_FALSE(decode(bad_in, back));
}

// Frames of `payload` bytes of clock readings each, committed through the recorder's API.
void record_cycle(FlightRecorder& recorder, std::uint64_t cycle, int readings) {
  recorder.begin_cycle(cycle, -1);
  for (int k = 0; k < readings; ++k) {
    recorder.clock_reading(EventTag::kTimingClock, static_cast<hal::TimeNs>(cycle * 1000 + k));
  }
  CycleDecision d;
  d.trials = static_cast<std::uint32_t>(cycle);
  recorder.end_cycle(d);
}

TEST(FlightRecorder, TheRingDropsItsOldestWholeFramesAndKnowsTheRunStartIsGone) {
  FlightRecorder recorder;
  ASSERT_TRUE(recorder.init(FlightRecorder::kMaxFrameBytes + 600));
  recorder.begin_run({1.0, 2.0, 0.5});
  for (std::uint64_t c = 0; c < 3; ++c) record_cycle(recorder, c, 10);
  EXPECT_TRUE(recorder.starts_at_run());
  EXPECT_EQ(recorder.frames(), 4u);  // the run's start and three cycles
  EXPECT_EQ(recorder.frames_dropped(), 0u);

  // Many more cycles than the ring holds, with no heap: the oldest go, whole.
  const hal::alloc::Scope heap;
  for (std::uint64_t c = 3; c < 5000; ++c) record_cycle(recorder, c, 1 + static_cast<int>(c % 40));
  EXPECT_EQ(heap.allocations(), 0u);
  EXPECT_FALSE(recorder.starts_at_run());
  EXPECT_GT(recorder.frames_dropped(), 4000u);

  // What is left reads back in order, each frame whole, ending at the last cycle.
  std::vector<std::uint8_t> bytes(recorder.used_bytes());
  ASSERT_EQ(recorder.copy_frames(bytes), bytes.size());
  ByteReader in(bytes);
  std::uint64_t expected = 0, frames = 0;
  static hal::LidarScan scan;
  while (in.remaining() > 0) {
    const auto kind = static_cast<FrameKind>(in.u8());
    EXPECT_EQ(kind, FrameKind::kCycle);
    EXPECT_EQ(in.u8(), 0u);  // not truncated
    ByteReader frame(in.bytes(in.u32()));
    const std::uint64_t cycle = frame.u64();
    if (frames > 0) {
      EXPECT_EQ(cycle, expected);
    }
    expected = cycle + 1;
    (void)frame.i64();
    ClockSteps clocks;
    RecordedEvent e;
    const char* what = nullptr;
    int readings = 0;
    while (frame.remaining() > 0) {
      ASSERT_TRUE(read_event(frame, clocks, e, scan, what)) << what;
      if (e.tag == EventTag::kTimingClock) {
        EXPECT_EQ(e.time_ns, static_cast<hal::TimeNs>(cycle * 1000 + readings));
        ++readings;
      }
    }
    EXPECT_EQ(e.tag, EventTag::kDecision);
    EXPECT_EQ(e.decision.trials, cycle);
    EXPECT_EQ(readings, 1 + static_cast<int>(cycle % 40));
    ++frames;
  }
  EXPECT_TRUE(in.ok());
  EXPECT_EQ(frames, recorder.frames());
  EXPECT_EQ(expected, 5000u);
}

TEST(FlightRecorder, AFrameTooLargeIsCutAndMarkedAndEventsBetweenCyclesAreCounted) {
  FlightRecorder recorder;
  ASSERT_TRUE(recorder.init(4 * FlightRecorder::kMaxFrameBytes));
  recorder.begin_run({});
  record_cycle(recorder, 0, 100'000);  // far more readings than a frame holds
  EXPECT_EQ(recorder.frames_truncated(), 1u);
  EXPECT_EQ(recorder.largest_frame_bytes(), FlightRecorder::kMaxFrameBytes);
  EXPECT_EQ(recorder.event(EventTag::kWorldClock), nullptr);  // no frame open
  EXPECT_EQ(recorder.unframed_events(), 1u);
}

TEST(FlightRecorder, TheLargestFrameIsTheRunsOwn) {
  FlightRecorder recorder;
  ASSERT_TRUE(recorder.init(4 * FlightRecorder::kMaxFrameBytes));
  recorder.begin_run({});
  record_cycle(recorder, 0, 200);
  const std::size_t large = recorder.largest_frame_bytes();
  recorder.begin_run({});
  record_cycle(recorder, 0, 2);
  EXPECT_GT(large, recorder.largest_frame_bytes());
  EXPECT_GT(recorder.largest_frame_bytes(), 0u);
}

TEST(FlightRecorder, OffItRecordsNothingAndARingTooSmallIsRefused) {
  FlightRecorder off;
  ASSERT_TRUE(off.init(0));
  off.begin_run({});
  record_cycle(off, 0, 3);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.frames(), 0u);
  EXPECT_EQ(off.unframed_events(), 0u);
  FlightRecorder tiny;
  EXPECT_FALSE(tiny.init(1000));
}

TEST(RecordingTriggers, AStopRaisedWritesOnceASpanAndTheOperatorAlwaysWithinTheCap) {
  RecorderConfig config;
  config.seconds = 20;
  config.max_files = 3;
  RecordingTriggers t;
  t.configure(config);
  hal::FixedString<64> why;
  const auto bit = [](StopReason r) { return 1u << static_cast<std::uint32_t>(r); };
  const hal::TimeNs s = hal::ms_to_ns(1000);
  EXPECT_FALSE(t.after_cycle(0, 0, 0, why));
  ASSERT_TRUE(t.after_cycle(bit(StopReason::kLidarStale), 0, 1 * s, why));
  EXPECT_EQ(why.view(), "stop-lidar-stale");
  t.written(1 * s, true);
  EXPECT_FALSE(t.after_cycle(bit(StopReason::kLidarStale), 0, 2 * s, why));  // still the same stop
  EXPECT_FALSE(t.after_cycle(0, 0, 3 * s, why));
  // Raised again 4 s later: within the 20 s the last file holds, so none.
  EXPECT_FALSE(t.after_cycle(bit(StopReason::kBaseFault), 0, 5 * s, why));
  EXPECT_EQ(t.skipped(), 1u);
  // The operator's request is never too soon.
  ASSERT_TRUE(t.after_cycle(bit(StopReason::kBaseFault), 1, 6 * s, why));
  EXPECT_EQ(why.view(), "command");
  t.written(6 * s, false);
  ASSERT_TRUE(t.after_cycle(bit(StopReason::kOperatorStop), 1, 30 * s, why));
  EXPECT_EQ(why.view(), "stop-operator-stop");
  t.written(30 * s, true);
  // Three files: the cap.
  EXPECT_FALSE(t.after_cycle(bit(StopReason::kOperatorStop), 2, 31 * s, why));
  EXPECT_EQ(t.skipped(), 2u);
}

}  // namespace
}  // namespace socnav::firmware
