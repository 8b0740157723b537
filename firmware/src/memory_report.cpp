#include "socnav/firmware/memory_report.hpp"

#include <cinttypes>

#include "socnav/firmware/firmware.hpp"
#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {

MemoryFigures memory_figures(const Firmware& firmware) {
  MemoryFigures m;
  m.static_bytes = sizeof(Firmware);
  m.heap_allocations_after_init = firmware.executive().loop_stats().heap_allocations_after_init;
  m.malloc_counted = hal::alloc::counts_malloc();
  const InitHeap& heap = firmware.init_heap();
  const ModuleMemory modules[] = {
      {"navigation", sizeof(planner::Navigation), firmware.navigation().map_heap_bytes()},
      {"social_planner", sizeof(planner::SocialPlanner), heap.social_planner_bytes},
      {"laser_people", sizeof(perception::LaserPeople), 0},
      {"sensor_snapshot", sizeof(SensorSnapshot), 0},
      {"telemetry", sizeof(TelemetryHistory), 0},
      {"command_channel", sizeof(CommandChannel), 0},
      {"executive", sizeof(Executive), 0},
      {"flight_recorder", sizeof(FlightRecorder), firmware.recorder().ring_bytes()},
  };
  for (const ModuleMemory& module : modules) {
    if (m.module_count == m.modules.size()) break;
    m.modules[m.module_count++] = module;
    m.init_heap_bytes += module.init_heap_bytes;
  }
  return m;
}

void write_memory_json(const MemoryFigures& m, JsonWriter& json) {
  json.begin_object("memory");
  json.value("static_bytes", std::uint64_t{m.static_bytes});
  json.value("init_heap_bytes", m.init_heap_bytes);
  json.begin_array("modules");
  for (std::size_t i = 0; i < m.module_count; ++i) {
    json.begin_object();
    json.value("name", m.modules[i].name);
    json.value("static_bytes", std::uint64_t{m.modules[i].static_bytes});
    json.value("init_heap_bytes", m.modules[i].init_heap_bytes);
    json.end_object();
  }
  json.end_array();
  json.value("heap_allocations_after_init", m.heap_allocations_after_init);
  json.value("host_stub_bytes", std::uint64_t{m.host_stub_bytes});
  json.value("host_stub_heap_allocations", m.host_stub_heap_allocations);
  json.value("malloc_counted", m.malloc_counted);
  json.end_object();
}

void print_memory_report(const MemoryFigures& m, std::FILE* out) {
  const auto mb = [](std::uint64_t bytes) {
    return static_cast<double>(bytes) / (1024.0 * 1024.0);
  };
  std::fprintf(out, "memory static=%.1fMB init_heap=%.1fMB heap_after_init=%" PRIu64 "%s\n",
               mb(m.static_bytes), mb(m.init_heap_bytes), m.heap_allocations_after_init,
               m.malloc_counted ? "" : " (operator new only: malloc not counted in this build)");
  for (std::size_t i = 0; i < m.module_count; ++i) {
    std::fprintf(out, "  %-16s static %8.2fMB  init heap %8.2fMB\n", m.modules[i].name,
                 mb(m.modules[i].static_bytes), mb(m.modules[i].init_heap_bytes));
  }
}

}  // namespace socnav::firmware
