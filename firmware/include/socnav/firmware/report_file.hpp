#pragma once
// The machine-readable report both programs write: program, navigation (simulation only),
// timing and memory.
#include <cstdint>

#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/navigation_summary.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::firmware {

struct ReportContents {
  const char* program = "";
  const Firmware* firmware = nullptr;
  const NavigationSummary* navigation = nullptr;  // simulated runs only
  const PlannerReport* planner = nullptr;         // all runs' figures; default: the firmware's last
  const char* scenario = nullptr;
  std::uint64_t seed = 0;
  bool host_stub = false;  // ran on the simulated world
  std::uint64_t host_stub_heap_allocations = 0;
};

hal::Status write_report_file(const char* path, const ReportContents& contents);

}  // namespace socnav::firmware
