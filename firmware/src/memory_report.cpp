#include "socnav/firmware/memory_report.hpp"

namespace socnav::firmware {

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
