#pragma once
// Bit-exact replay: the firmware's own code run again on a flight recording's inputs, cycle by
// cycle, each cycle's device calls and decision checked against the recorded ones. A search
// capped by trials repeats exactly; one capped by time does too, because its clock readings are
// among the inputs played back, so it stops at the recorded trial.
#include <cstdint>

#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/recording_file.hpp"
#include "socnav/firmware/replay_io.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::firmware {

struct ReplayOutcome {
  std::uint64_t cycles = 0;  // cycles replayed and found identical
  bool identical = false;
  std::uint64_t first_difference_cycle = 0;  // the firmware's cycle number (from 0 in its run)
  hal::FixedString<320> difference;
};

// Whether `recording` holds what a bit-exact replay needs: its run from the start, every frame
// whole, and no images (which it never keeps) to stand in for. The reason when not.
hal::Status check_replayable(const Recording& recording);

// Runs `firmware`, which must be built on `io` (itself on `recording`), over the recording.
// An error: the recording cannot be replayed (check_replayable), or the firmware would not
// start on its configuration or map.
hal::Result<ReplayOutcome> replay(const Recording& recording, ReplayIo& io, Firmware& firmware);

}  // namespace socnav::firmware
