#pragma once
// The report's "memory" block: the static footprint and the heap taken at initialisation, by
// module, and the heap use after init (none: the loop's rule).
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "socnav/firmware/json_writer.hpp"

namespace socnav::firmware {

// One module of the firmware: its static storage (inside the Firmware object) and the heap its
// initialisation took (pools sized from the configuration, the map's loading), as the allocation
// counter saw it.
struct ModuleMemory {
  const char* name = "";
  std::size_t static_bytes = 0;
  std::uint64_t init_heap_bytes = 0;
};

struct MemoryFigures {
  static constexpr std::size_t kModules = 9;
  std::size_t static_bytes = 0;       // the whole Firmware object
  std::uint64_t init_heap_bytes = 0;  // all modules'
  std::array<ModuleMemory, kModules> modules{};
  std::size_t module_count = 0;
  std::uint64_t heap_allocations_after_init = 0;  // inside the firmware's cycles
  std::size_t host_stub_bytes = 0;                // the simulated world (0 on the robot)
  std::uint64_t host_stub_heap_allocations = 0;
  bool malloc_counted = false;  // false under a sanitizer: then only operator new is counted
};

class Firmware;

// The figures of a firmware as it stands; the host stub's are filled in by the caller that has one.
MemoryFigures memory_figures(const Firmware& firmware);
void write_memory_json(const MemoryFigures& m, JsonWriter& json);
// The same as text, after the timing report.
void print_memory_report(const MemoryFigures& m, std::FILE* out);

}  // namespace socnav::firmware
