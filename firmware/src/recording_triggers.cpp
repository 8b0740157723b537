#include "socnav/firmware/recording_triggers.hpp"

#include "socnav/firmware/supervisor.hpp"

namespace socnav::firmware {

void RecordingTriggers::configure(const RecorderConfig& config) {
  spacing_ns_ = hal::ms_to_ns(std::int64_t{config.seconds} * 1000);
  max_files_ = config.max_files;
  files_ = 0;
  last_stops_ = 0;
  last_requests_ = 0;
  last_stop_file_ns_ = -1;
  skipped_ = 0;
}

bool RecordingTriggers::after_cycle(std::uint32_t active_stops, std::uint64_t record_requests,
                                    hal::TimeNs now_ns, hal::FixedString<64>& why) {
  const std::uint32_t raised = active_stops & ~last_stops_;
  last_stops_ = active_stops;
  const bool asked = record_requests != last_requests_;
  last_requests_ = record_requests;
  if (!asked && raised == 0) return false;
  const bool too_soon =
      !asked && last_stop_file_ns_ >= 0 && now_ns - last_stop_file_ns_ < spacing_ns_;
  if (files_ >= max_files_ || too_soon) {
    ++skipped_;
    return false;
  }
  if (asked) {
    why.assign("command");
    return true;
  }
  for (std::uint32_t r = 0; r < kStopReasonCount; ++r) {
    if ((raised & (1u << r)) != 0) {
      why.format("stop-%s", to_string(static_cast<StopReason>(r)));
      break;
    }
  }
  return true;
}

void RecordingTriggers::written(hal::TimeNs now_ns, bool for_stop) {
  ++files_;
  if (for_stop) last_stop_file_ns_ = now_ns;
}

}  // namespace socnav::firmware
