#pragma once
// The flight recorder: the loop's inputs and decisions, cycle by cycle, in a ring of fixed size
// allocated at initialisation. The recording taps (recording_taps.hpp) append each device call's
// result to the open frame as it happens; the firmware opens a frame at the start of each run and
// each cycle and commits it at the end, dropping the oldest whole frames when the ring is full.
// Nothing here allocates or blocks after init(): the file is written outside the cycle from a
// copy (recording_file.hpp).
#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "socnav/firmware/byte_codec.hpp"
#include "socnav/firmware/cycle_decision.hpp"
#include "socnav/firmware/map_frame.hpp"
#include "socnav/firmware/recorded_event.hpp"
#include "socnav/firmware/recording_format.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::firmware {

class FlightRecorder {
 public:
  // A cycle's frame: a full UST-20LX scan with intensities (8.7 kB), the command lines and the
  // stages' clock readings, with room to spare (the search's own readings are not recorded, only
  // where the deadline cut it). A paper-scenario cycle takes under 5 kB. A larger frame is cut
  // and marked, and its recording cannot be replayed.
  static constexpr std::size_t kMaxFrameBytes = 32 * 1024;

  // Initialisation: a ring of `ring_bytes` (0: the recorder is off and records nothing).
  hal::Status init(std::size_t ring_bytes);
  bool enabled() const { return ring_bytes_ > 0; }
  std::size_t ring_bytes() const { return ring_bytes_; }

  // A new run: the ring and its figures are emptied and the run-start frame opened (committed by
  // begin_cycle).
  void begin_run(const MapPose& initial_pose);
  // Commits the open frame and opens the frame of cycle `cycle`.
  void begin_cycle(std::uint64_t cycle, hal::TimeNs scheduled_start_ns);
  // Closes the cycle's frame with its decision and commits it.
  void end_cycle(const CycleDecision& decision);

  // Where a tap writes an event, or null when no frame is open (the recorder off, or a device
  // called between cycles: counted as unframed).
  ByteWriter* event(EventTag tag);
  // A clock's reading as a step from the frame's previous one (ClockSteps).
  void clock_reading(EventTag clock, hal::TimeNs reading_ns);

  // What the ring holds.
  std::uint64_t frames() const { return frames_; }
  std::size_t used_bytes() const { return used_; }
  // The ring's frames, oldest first, each as u8 kind, u8 flags, u32 size, payload: `out` needs
  // used_bytes(). Returns the bytes copied (0 when `out` is too small).
  std::size_t copy_frames(std::span<std::uint8_t> out) const;
  bool starts_at_run() const { return run_start_kept_; }
  std::uint64_t frames_dropped() const { return frames_dropped_; }
  std::uint64_t frames_truncated() const { return frames_truncated_; }
  std::uint64_t unframed_events() const { return unframed_events_; }
  // The run's largest frame: how close its cycles come to kMaxFrameBytes. Per run, like the
  // ring, so that a long process can tell a frame that grows from run to run from one rare
  // crowd's large frame long ago.
  std::size_t largest_frame_bytes() const { return largest_frame_; }

 private:
  static constexpr std::size_t kFrameHeaderBytes = 6;  // kind, flags, u32 size
  void open(FrameKind kind);
  void commit();
  void drop_oldest();
  void ring_write(std::size_t at, const std::uint8_t* p, std::size_t n);
  void ring_read(std::size_t at, std::uint8_t* p, std::size_t n) const;

  std::unique_ptr<std::uint8_t[]> ring_;
  std::size_t ring_bytes_ = 0;
  std::size_t head_ = 0;  // where the next frame goes
  std::size_t tail_ = 0;  // the oldest frame
  std::size_t used_ = 0;
  std::uint64_t frames_ = 0;
  bool run_start_kept_ = false;
  std::uint64_t frames_dropped_ = 0;
  std::uint64_t frames_truncated_ = 0;
  std::uint64_t unframed_events_ = 0;
  std::size_t largest_frame_ = 0;

  std::array<std::uint8_t, kMaxFrameBytes> staging_{};
  ByteWriter writer_{staging_};
  FrameKind kind_ = FrameKind::kCycle;
  ClockSteps clocks_;
  bool open_ = false;
};

}  // namespace socnav::firmware
