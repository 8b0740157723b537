#include "socnav/firmware/memory_report.hpp"

#include "socnav/firmware/firmware.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {

MemoryFigures memory_figures(const Firmware& firmware) {
  MemoryFigures m;
  m.static_bytes = sizeof(Firmware);
  m.heap_allocations_after_init = firmware.executive().loop_stats().heap_allocations_after_init;
  m.malloc_counted = hal::alloc::counts_malloc();
  return m;
}

void write_memory_json(const MemoryFigures& m, JsonWriter& json) {
  json.begin_object("memory");
  json.value("static_bytes", std::uint64_t{m.static_bytes});
  json.value("heap_allocations_after_init", m.heap_allocations_after_init);
  json.value("host_stub_bytes", std::uint64_t{m.host_stub_bytes});
  json.value("host_stub_heap_allocations", m.host_stub_heap_allocations);
  json.value("malloc_counted", m.malloc_counted);
  json.end_object();
}

}  // namespace socnav::firmware
