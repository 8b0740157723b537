// Flight recordings of simulated runs, replayed through the firmware's own code: every device call
// and decision repeats, the time-capped search included; a changed recording is caught at the
// cycle it was changed in; a recording that cannot be replayed says why; a broken file is an
// error, never a crash.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../sim/shipped_scenario.hpp"
#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recording_file.hpp"
#include "socnav/firmware/recording_writer.hpp"
#include "socnav/firmware/replay_io.hpp"
#include "socnav/firmware/replayer.hpp"
#include "socnav/hal/alloc_counter.hpp"
#include "socnav/sim/sim_session.hpp"

namespace socnav::firmware {
namespace {

std::string temp_path(const char* name) {
  return ::testing::TempDir() + name;
}

// A session that has run `cycles` cycles of `scenario` for `seed` (null, and a failure, when it
// cannot start); `heap_in_cycles`, when given, gets the allocations the cycles made.
std::unique_ptr<SimSession> run_session(const Config& config, const char* scenario,
                                        std::uint64_t seed, int cycles,
                                        std::uint64_t* heap_in_cycles = nullptr) {
  auto session = std::make_unique<SimSession>();
  auto drawn = test::shipped_scenario(scenario, seed);
  if (!session->init(config) || !drawn || !session->begin_run(drawn.value(), seed)) {
    ADD_FAILURE() << "the run of " << scenario << " does not start";
    return nullptr;
  }
  SimRunResult result;
  const hal::alloc::Scope heap;
  session->run_cycles(static_cast<std::uint64_t>(cycles), result, /*stop_at_goal=*/false);
  if (heap_in_cycles != nullptr) *heap_in_cycles = heap.allocations();
  return session;
}

// The same, with the recording written to `path`.
void record_run(const Config& config, const char* scenario, std::uint64_t seed, int cycles,
                const std::string& path, std::uint64_t* heap_in_cycles = nullptr) {
  auto session = run_session(config, scenario, seed, cycles, heap_in_cycles);
  ASSERT_NE(session, nullptr);
  EXPECT_EQ(session->firmware().recorder().frames(), static_cast<std::uint64_t>(cycles) + 1);
  ASSERT_TRUE(write_recording(path.c_str(), session->firmware()));
}

hal::Result<ReplayOutcome> replay_recording(const Recording& recording) {
  auto io = std::make_unique<ReplayIo>(recording);
  auto firmware = std::make_unique<Firmware>(io->io());
  return replay(recording, *io, *firmware);
}

hal::Result<ReplayOutcome> replay_file(const std::string& path, Recording& recording) {
  if (hal::Status read = read_recording(path.c_str(), recording); !read) return read.error();
  return replay_recording(recording);
}

// Replays `path`'s run and expects every one of its `cycles` cycles identical.
void expect_identical(const std::string& path, std::uint64_t cycles) {
  Recording recording;
  auto outcome = replay_file(path, recording);
  ASSERT_TRUE(outcome) << outcome.error().message.c_str();
  EXPECT_TRUE(outcome.value().identical)
      << outcome.value().first_difference_cycle << ": " << outcome.value().difference.c_str();
  EXPECT_EQ(outcome.value().cycles, cycles);
  EXPECT_EQ(recording.frames.size(), cycles + 1);
}

Config quick_config() {
  Config config;
  config.sim.render_camera = false;
  return config;
}

TEST(Replay, ATimeCappedRunThroughScipAndCanopenRepeatsBitForBit) {
  Config config = quick_config();
  ASSERT_EQ(config.planner.social_max_trials, 0u);  // the search stops at its deadline
  ASSERT_EQ(config.sim.lidar_link, SimLidarLinkKind::kScip);
  ASSERT_EQ(config.sim.base_link, SimBaseLinkKind::kCanopen);
  const std::string path = temp_path("paper_time_capped.rec");
  std::uint64_t heap = 1;
  record_run(config, "paper", 3, 300, path, &heap);
  EXPECT_EQ(heap, 0u);  // the recorder and its taps take no heap in the cycles
  expect_identical(path, 300);
  std::remove(path.c_str());
}

TEST(Replay, TheFuzzSeedRecordingsAreThisBuildsAndReplayIdentical) {
  // The recordings are written with every configuration field, so a new field makes the seeds
  // another version's: the reader would refuse them and the fuzzer would start from nothing.
  // Written again by tests/fuzz/corpus/SOURCE.md's command.
  for (const char* name : {"paper_3_cycles.rec", "paper_3_cycles_trials_10.rec"}) {
    SCOPED_TRACE(name);
    expect_identical(std::string(SOCNAV_SOURCE_DIR "/tests/fuzz/corpus/recording/") + name, 3);
  }
}

TEST(Replay, RunsWithFaultsAndStopsRepeatToo) {
  Config config = quick_config();
  config.planner.social_max_trials = 40;
  // The lidar's dropout at 10 s and the hog at 40 s: both stop the robot, both clear.
  const std::string path = temp_path("paper_faults.rec");
  record_run(config, "paper_faults", 1, 450, path);
  expect_identical(path, 450);
  std::remove(path.c_str());
}

// Finds the byte offset of frame `k`'s payload in the file.
std::size_t payload_offset(const Recording& r, std::size_t k) {
  return static_cast<std::size_t>(r.frames[k].payload.data() - r.bytes.data());
}

TEST(Replay, AChangedInputOrDecisionIsNamedAtItsCycle) {
  Config config = quick_config();
  config.planner.social_max_trials = 20;
  const std::string path = temp_path("paper_changed.rec");
  record_run(config, "paper", 5, 120, path);
  Recording original;
  ASSERT_TRUE(read_recording(path.c_str(), original));

  // The decision of cycle 80 (frame 81) says Wait where the firmware went: its action byte is
  // the second of the decision, which ends the frame.
  {
    std::vector<std::uint8_t> bytes = original.bytes;
    const RecordedFrame& f = original.frames[81];
    std::uint8_t scratch[64];
    ByteWriter sized(scratch);
    encode(sized, CycleDecision{});
    const std::size_t decision_bytes = sized.size();
    bytes[payload_offset(original, 81) + f.payload.size() - decision_bytes + 1] ^= 0x01;
    Recording changed;
    ASSERT_TRUE(parse_recording(std::move(bytes), changed));
    auto outcome = replay_recording(changed);
    ASSERT_TRUE(outcome);
    EXPECT_FALSE(outcome.value().identical);
    EXPECT_EQ(outcome.value().first_difference_cycle, 80u);
    EXPECT_EQ(outcome.value().cycles, 80u);
    EXPECT_NE(std::string(outcome.value().difference.c_str()).find("action"), std::string::npos)
        << outcome.value().difference.c_str();
  }
  // The odometry of cycle 60 says the robot is 2 m off where it was: the pose the firmware works
  // from changes, and so does its command to the base, in that very cycle.
  {
    std::vector<std::uint8_t> bytes = original.bytes;
    ByteReader in(original.frames[61].payload);
    (void)in.u64();
    (void)in.i64();
    ClockSteps clocks;
    RecordedEvent e;
    static hal::LidarScan scan;
    const char* what = nullptr;
    std::size_t odometry_at = 0;
    while (odometry_at == 0 && in.remaining() > 0) {
      const std::size_t at = in.position();
      ASSERT_TRUE(read_event(in, clocks, e, scan, what)) << what;
      if (e.tag == EventTag::kBaseRead &&
          e.result == static_cast<std::uint8_t>(hal::ReadResult::kNew)) {
        odometry_at = at;
      }
    }
    ASSERT_NE(odometry_at, 0u);
    // Tag, result, stamp (8), sequence (4), then x as a double: rewrite it.
    const std::size_t x_at = payload_offset(original, 61) + odometry_at + 1 + 1 + 8 + 4;
    ByteWriter x({bytes.data() + x_at, 8});
    x.f64(e.odometry.x_m + 2.0);
    Recording changed;
    ASSERT_TRUE(parse_recording(std::move(bytes), changed));
    auto outcome = replay_recording(changed);
    ASSERT_TRUE(outcome);
    EXPECT_FALSE(outcome.value().identical);
    EXPECT_EQ(outcome.value().first_difference_cycle, 60u) << outcome.value().difference.c_str();
  }
  std::remove(path.c_str());
}

// The robot program's writer: a copy handed over between cycles, written on its own thread, the
// same bytes as a recording written at once; a hand-over while it writes is refused, not queued.
TEST(Replay, TheWriterThreadWritesWhatTheRingHeldWhenItWasHandedOver) {
  Config config = quick_config();
  config.planner.social_max_trials = 10;
  auto session = run_session(config, "paper", 6, 40);
  ASSERT_NE(session, nullptr);
  RecordingWriter writer;
  ASSERT_TRUE(writer.start(session->firmware()));
  const std::string threaded = temp_path("writer_thread.rec");
  const std::string at_once = temp_path("writer_at_once.rec");
  ASSERT_TRUE(write_recording(at_once.c_str(), session->firmware()));
  {
    const hal::alloc::Scope heap;
    ASSERT_TRUE(writer.submit(threaded.c_str()));
    EXPECT_EQ(heap.allocations(), 0u);  // the loop's side of the hand-over
  }
  SimRunResult result;
  session->run_cycles(10, result, false);  // the loop goes on while the thread writes
  writer.wait_idle();
  writer.stop();
  EXPECT_EQ(writer.written(), 1u);
  EXPECT_EQ(writer.failed(), 0u);
  Recording a, b;
  ASSERT_TRUE(read_recording(threaded.c_str(), a));
  ASSERT_TRUE(read_recording(at_once.c_str(), b));
  EXPECT_EQ(a.bytes, b.bytes);
  EXPECT_EQ(a.frames.size(), 41u);
  // A directory that is not there: the failure is counted and said.
  RecordingWriter lost;
  ASSERT_TRUE(lost.start(session->firmware()));
  ASSERT_TRUE(lost.submit("/nonexistent-directory/x.rec"));
  lost.wait_idle();
  EXPECT_EQ(lost.failed(), 1u);
  EXPECT_NE(lost.last_error().view().find("cannot write"), std::string::npos);
  std::remove(threaded.c_str());
  std::remove(at_once.c_str());
}

TEST(Replay, ARecordingWhoseRingWrappedSaysWhyItCannotBeReplayed) {
  Config config = quick_config();
  config.planner.social_max_trials = 20;
  config.recorder.seconds = 1;  // ten cycles and more: the run's start is overwritten
  const std::string path = temp_path("paper_wrapped.rec");
  auto session = run_session(config, "paper", 2, 200);
  ASSERT_NE(session, nullptr);
  EXPECT_FALSE(session->firmware().recorder().starts_at_run());
  ASSERT_TRUE(write_recording(path.c_str(), session->firmware()));
  Recording recording;
  ASSERT_TRUE(read_recording(path.c_str(), recording));
  EXPECT_GT(recording.frames_dropped, 0u);
  EXPECT_GE(recording.frames.size(), 10u);  // at least the configured second
  const hal::Status replayable = check_replayable(recording);
  ASSERT_FALSE(replayable);
  EXPECT_NE(replayable.error().message.view().find("overwritten"), std::string::npos);
  std::remove(path.c_str());
}

TEST(Replay, EveryCutOfARecordingIsAnErrorAndNoCrash) {
  Config config = quick_config();
  config.planner.social_max_trials = 10;
  const std::string path = temp_path("paper_cut.rec");
  record_run(config, "paper", 4, 5, path);
  Recording whole;
  ASSERT_TRUE(read_recording(path.c_str(), whole));
  // Every length short of the whole file, in steps through the header and config, the map and
  // the frames.
  for (std::size_t n = 0; n < whole.bytes.size(); n += (n < 4096 ? 1 : 97)) {
    Recording cut;
    std::vector<std::uint8_t> prefix(whole.bytes.begin(), whole.bytes.begin() + n);
    EXPECT_FALSE(parse_recording(std::move(prefix), cut)) << n;
  }
  // Another version, and a stranger's file.
  std::vector<std::uint8_t> other = whole.bytes;
  other[8] = 99;
  Recording r;
  const hal::Status version = parse_recording(other, r);
  ASSERT_FALSE(version);
  EXPECT_NE(version.error().message.view().find("version 99"), std::string::npos);
  EXPECT_FALSE(parse_recording(std::vector<std::uint8_t>(100, 0x20), r));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace socnav::firmware
