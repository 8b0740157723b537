#include "socnav/firmware/report_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "socnav/firmware/json_writer.hpp"
#include "socnav/firmware/memory_report.hpp"
#include "socnav/firmware/timing_report.hpp"

namespace socnav::firmware {

hal::Status write_report_file(const char* path, const ReportContents& c) {
  std::FILE* out = std::fopen(path, "w");
  if (out == nullptr) {
    return hal::Error::make(hal::ErrorCode::kIo, "%s: cannot write: %s", path,
                            std::strerror(errno));
  }
  JsonWriter json(out);
  json.begin_object();
  json.value("program", c.program);
  if (c.scenario != nullptr) {
    json.value("scenario", c.scenario);
    json.value("seed", c.seed);
  }
  if (c.section != nullptr) c.section->write(json);
  if (c.base != nullptr) c.base->write(json);
  const PlannerReport planner = c.planner != nullptr ? *c.planner : c.firmware->planner_report();
  const GazeReport gaze = c.firmware->gaze_report();  // counted over all runs
  const BaseIoReport base = c.firmware->base_io_report();
  write_timing_json(c.firmware->executive(), json, &planner, &gaze, &base);
  MemoryFigures memory = memory_figures(*c.firmware);
  if (c.host_stub_bytes > 0) {
    memory.host_stub_bytes = c.host_stub_bytes;
    memory.host_stub_heap_allocations = c.host_stub_heap_allocations;
  }
  write_memory_json(memory, json);
  json.end_object();
  json.finish();
  if (std::fclose(out) != 0) return hal::Error::make(hal::ErrorCode::kIo, "%s: write failed", path);
  return hal::Status::success();
}

}  // namespace socnav::firmware
