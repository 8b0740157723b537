#pragma once
// When the robot program writes its flight recording besides on exit: in the cycle a supervisor
// stop is raised (at most one file a recorder.seconds of robot time, so that two files do not
// hold the same seconds), and when the operator sends `record`; at most recorder.max_files in all.
#include <cstdint>

#include "socnav/firmware/config.hpp"
#include "socnav/hal/fixed_string.hpp"
#include "socnav/hal/time.hpp"

namespace socnav::firmware {

class RecordingTriggers {
 public:
  void configure(const RecorderConfig& config);
  // After each cycle, with the supervisor's active stops and the operator's `record` count: true
  // when a file is due, `why` naming it ("stop-lidar-stale", "command").
  bool after_cycle(std::uint32_t active_stops, std::uint64_t record_requests, hal::TimeNs now_ns,
                   hal::FixedString<64>& why);
  // The file due was written (or handed to the writer): it counts against max_files.
  void written(hal::TimeNs now_ns, bool for_stop);
  std::uint64_t skipped() const { return skipped_; }  // due, but past max_files or too soon

 private:
  hal::TimeNs spacing_ns_ = 0;
  std::uint32_t max_files_ = 0;
  std::uint32_t files_ = 0;
  std::uint32_t last_stops_ = 0;
  std::uint64_t last_requests_ = 0;
  hal::TimeNs last_stop_file_ns_ = -1;
  std::uint64_t skipped_ = 0;
};

}  // namespace socnav::firmware
