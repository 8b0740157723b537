#pragma once
// The machine-readable report both programs write: program, the program's own sections (the
// simulator's navigation figures, the robot program's commands), timing and memory.
#include <cstddef>
#include <cstdint>

#include "socnav/firmware/firmware.hpp"
#include "socnav/firmware/json_writer.hpp"
#include "socnav/hal/result.hpp"

namespace socnav::firmware {

// A section a program adds to the report, written after "program" (and the scenario).
class ReportSection {
 public:
  virtual ~ReportSection() = default;
  virtual void write(JsonWriter& json) const = 0;
};

struct ReportContents {
  const char* program = "";
  const Firmware* firmware = nullptr;
  const ReportSection* section = nullptr;  // optional
  const ReportSection* base = nullptr;     // optional: the base block, after the section
  const PlannerReport* planner = nullptr;  // all runs' figures; default: the firmware's last
  const char* scenario = nullptr;
  std::uint64_t seed = 0;
  std::size_t host_stub_bytes = 0;  // the simulated world's, when it ran on one
  std::uint64_t host_stub_heap_allocations = 0;
};

hal::Status write_report_file(const char* path, const ReportContents& contents);

}  // namespace socnav::firmware
