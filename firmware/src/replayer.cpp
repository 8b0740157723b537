#include "socnav/firmware/replayer.hpp"

namespace socnav::firmware {

hal::Status check_replayable(const Recording& r) {
  const auto no = [](const char* why) {
    return hal::Error::make(hal::ErrorCode::kUnavailable, "cannot be replayed: %s", why);
  };
  if ((r.flags & kStartsAtRun) == 0 || r.frames.empty() ||
      r.frames.front().kind != FrameKind::kRunStart) {
    return no(
        "its ring had overwritten the start of the run; the state the firmware had before "
        "its first frame is not recorded (make recorder.seconds cover the run)");
  }
  if ((r.flags & kHasTruncatedFrame) != 0) {
    return no("a cycle's frame outgrew the recorder's frame size and was cut");
  }
  if (r.unframed_events > 0) {
    return no("devices were called between cycles, outside any recorded frame");
  }
  if (r.config.perception.camera_people == CameraPeopleSource::kVision) {
    return no(
        "its people came from camera images (perception.camera_people: vision), which a "
        "recording never keeps");
  }
  return hal::Status::success();
}

hal::Result<ReplayOutcome> replay(const Recording& recording, ReplayIo& io, Firmware& firmware) {
  if (hal::Status ok = check_replayable(recording); !ok) return ok.error();
  Config config = recording.config;
  config.recorder.seconds = 0;  // the replay keeps no recording of its own; decisions are equal
  if (hal::Status s = firmware.init(config); !s) return s.error();
  const RecordedMap& map = recording.map;
  if (map.width > 0) {
    hal::Status set = firmware.navigation().set_map(map.width, map.height, map.resolution_m,
                                                    map.origin_x_m, map.origin_y_m, map.states);
    if (!set) return set.error();
  }

  ReplayOutcome outcome;
  const auto differs = [&outcome](std::uint64_t cycle, const char* what) {
    outcome.first_difference_cycle = cycle;
    outcome.difference.format("%s", what);
    return outcome;
  };
  for (const RecordedFrame& frame : recording.frames) {
    io.play(frame.payload);
    ByteReader& in = io.reader();
    std::uint64_t cycle = 0;
    if (frame.kind == FrameKind::kRunStart) {
      MapPose pose;
      pose.x_m = in.f64();
      pose.y_m = in.f64();
      pose.yaw_rad = in.f64();
      firmware.begin_run(pose);
    } else {
      cycle = in.u64();
      const hal::TimeNs scheduled_ns = in.i64();
      if (!in.ok()) return differs(outcome.cycles, "a cycle's frame is cut short");
      if (cycle != firmware.executive().loop_stats().cycles) {
        hal::FixedString<128> what;
        what.format("the recording's cycle %llu comes where the replay is at cycle %llu",
                    static_cast<unsigned long long>(cycle),
                    static_cast<unsigned long long>(firmware.executive().loop_stats().cycles));
        return differs(cycle, what.c_str());
      }
      // A search the deadline ended stops at the same place, whatever this machine's clock says.
      CycleDecision ahead;
      if (!io.frame_decision(ahead)) return differs(cycle, "a cycle's frame has no decision");
      firmware.replay_search(ahead.cut);
      (void)firmware.run_cycle(scheduled_ns);
    }
    if (io.diverged()) return differs(cycle, io.difference().c_str());
    const bool cycle_frame = frame.kind == FrameKind::kCycle;
    const std::uint8_t next = io.peek_tag();
    if (cycle_frame ? next != static_cast<std::uint8_t>(EventTag::kDecision) : next != 0) {
      hal::FixedString<256> what;
      what.format("the firmware made fewer device calls than recorded: %s was not asked for",
                  to_string(static_cast<EventTag>(next)));
      return differs(cycle, what.c_str());
    }
    if (!cycle_frame) continue;
    (void)in.u8();
    const CycleDecision recorded = decode_decision(in);
    if (!in.ok() || !in.at_end()) return differs(cycle, "a cycle's decision is cut short");
    const CycleDecision replayed = firmware.decision();
    if (!(recorded == replayed))
      return differs(cycle, describe_difference(recorded, replayed).c_str());
    ++outcome.cycles;
  }
  outcome.identical = true;
  return outcome;
}

}  // namespace socnav::firmware
