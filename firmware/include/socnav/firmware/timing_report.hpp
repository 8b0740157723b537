#pragma once
// The timing-budget report, read at a glance (after PX4's `perf` and ArduPilot's scheduler
// report): a versioned first line, the loop line, one row per stage, the cycle histogram, END.
// The JSON form carries the same figures under the report's "timing" key.
#include <cstdio>

#include "socnav/firmware/base_io_report.hpp"
#include "socnav/firmware/executive.hpp"
#include "socnav/firmware/gaze_report.hpp"
#include "socnav/firmware/json_writer.hpp"
#include "socnav/firmware/planner_report.hpp"

namespace socnav::firmware {

inline constexpr const char* kTimingReportVersion = "socnav-timing v1";

// With `planner`, a "planner" line (and object) after the stages; with `gaze`, a "gaze" line;
// with `base`, a "base_driver" line: the time the sense and control stages spent in the base.
void print_timing_report(const Executive& executive, std::FILE* out,
                         const PlannerReport* planner = nullptr, const GazeReport* gaze = nullptr,
                         const BaseIoReport* base = nullptr);
// Writes the "timing" object.
void write_timing_json(const Executive& executive, JsonWriter& json,
                       const PlannerReport* planner = nullptr, const GazeReport* gaze = nullptr,
                       const BaseIoReport* base = nullptr);

}  // namespace socnav::firmware
