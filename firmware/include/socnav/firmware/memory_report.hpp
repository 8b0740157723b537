#pragma once
// The report's "memory" block: static footprint and heap use after init.
#include <cstddef>
#include <cstdint>

#include "socnav/firmware/json_writer.hpp"

namespace socnav::firmware {

struct MemoryFigures {
  std::size_t static_bytes = 0;                   // the loop's statically allocated state
  std::uint64_t heap_allocations_after_init = 0;  // inside the firmware's cycles
  std::size_t host_stub_bytes = 0;                // the simulated world (0 on the robot)
  std::uint64_t host_stub_heap_allocations = 0;
  bool malloc_counted = false;  // false under a sanitizer: then only operator new is counted
};

class Firmware;

// The figures of a firmware as it stands; the host stub's are filled in by the caller that has one.
MemoryFigures memory_figures(const Firmware& firmware);
void write_memory_json(const MemoryFigures& m, JsonWriter& json);

}  // namespace socnav::firmware
