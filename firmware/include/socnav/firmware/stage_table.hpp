#pragma once
// The cycle's stages, in the order they run, with a rate and a time budget each. The table is
// data (ArduPilot's scheduler table, F Prime's rate groups): one per target, picked at compile
// time, and the configuration file may override each entry. What runs in each slot is bound next
// to it, in one table: Firmware::stage_bindings() (firmware.cpp).
#include <array>
#include <cstdint>
#include <string_view>

namespace socnav::firmware {

enum class StageId : std::uint8_t {
  kSense,      // poll the HAL: latest scan, frame, odometry
  kLegs,       // leg candidates from the scan
  kPersons,    // people in the camera image
  kGaze,       // eye contact per visible face
  kTrack,      // fusion and Kalman tracks
  kAwareness,  // G(t) per track
  kLocalise,   // Monte Carlo localisation: the pose on the map
  kBelief,     // particle belief from the tracks
  kPlan,       // DESPOT: Go / Wait / Avoid in the time left
  kControl,    // path follower, limits, supervisor gate, base command
  kReport,     // telemetry for the reports
  kCount,
};
inline constexpr std::size_t kStageCount = static_cast<std::size_t>(StageId::kCount);

constexpr std::size_t index_of(StageId id) {
  return static_cast<std::size_t>(id);
}

enum class StageKind : std::uint8_t {
  kEssential,  // always runs (reading the sensors, commanding the base)
  kSkippable,  // skipped, and the skip counted, when less of the cycle is left than its budget
  kAnytime,    // runs with what is left of the cycle, up to its budget (the planner)
};

struct StageSpec {
  StageId id;
  std::string_view name;
  // Runs every `rate_divisor`-th cycle (1 = every cycle): slow vision on a small CPU says so here.
  std::uint32_t rate_divisor;
  std::uint32_t budget_us;
  StageKind kind;
};

using StageTable = std::array<StageSpec, kStageCount>;

// Budgets for a 100 ms cycle on an x86-64 robot PC.
inline constexpr StageTable kX86StageTable = {{
    {StageId::kSense, "sense", 1, 2'000, StageKind::kEssential},
    {StageId::kLegs, "legs", 1, 1'000, StageKind::kSkippable},
    {StageId::kPersons, "persons", 1, 15'000, StageKind::kSkippable},
    {StageId::kGaze, "gaze", 1, 5'000, StageKind::kSkippable},
    {StageId::kTrack, "track", 1, 1'000, StageKind::kSkippable},
    {StageId::kAwareness, "awareness", 1, 200, StageKind::kSkippable},
    {StageId::kLocalise, "localise", 1, 5'000, StageKind::kSkippable},
    {StageId::kBelief, "belief", 1, 5'000, StageKind::kSkippable},
    {StageId::kPlan, "plan", 1, 60'000, StageKind::kAnytime},
    {StageId::kControl, "control", 1, 1'000, StageKind::kEssential},
    {StageId::kReport, "report", 1, 500, StageKind::kSkippable},
}};

// A Jetson (aarch64): slower cores; vision every second cycle.
inline constexpr StageTable kJetsonStageTable = {{
    {StageId::kSense, "sense", 1, 3'000, StageKind::kEssential},
    {StageId::kLegs, "legs", 1, 2'000, StageKind::kSkippable},
    {StageId::kPersons, "persons", 2, 25'000, StageKind::kSkippable},
    {StageId::kGaze, "gaze", 2, 8'000, StageKind::kSkippable},
    {StageId::kTrack, "track", 1, 2'000, StageKind::kSkippable},
    {StageId::kAwareness, "awareness", 1, 300, StageKind::kSkippable},
    {StageId::kLocalise, "localise", 1, 8'000, StageKind::kSkippable},
    {StageId::kBelief, "belief", 1, 8'000, StageKind::kSkippable},
    {StageId::kPlan, "plan", 1, 37'000, StageKind::kAnytime},
    {StageId::kControl, "control", 1, 1'500, StageKind::kEssential},
    {StageId::kReport, "report", 1, 700, StageKind::kSkippable},
}};

// A Jetson TK1 (32-bit ARM): vision every third cycle, a smaller planning budget.
inline constexpr StageTable kTk1StageTable = {{
    {StageId::kSense, "sense", 1, 4'000, StageKind::kEssential},
    {StageId::kLegs, "legs", 1, 3'000, StageKind::kSkippable},
    {StageId::kPersons, "persons", 3, 30'000, StageKind::kSkippable},
    {StageId::kGaze, "gaze", 3, 10'000, StageKind::kSkippable},
    {StageId::kTrack, "track", 1, 3'000, StageKind::kSkippable},
    {StageId::kAwareness, "awareness", 1, 500, StageKind::kSkippable},
    {StageId::kLocalise, "localise", 1, 10'000, StageKind::kSkippable},
    {StageId::kBelief, "belief", 1, 10'000, StageKind::kSkippable},
    {StageId::kPlan, "plan", 1, 26'000, StageKind::kAnytime},
    {StageId::kControl, "control", 1, 2'000, StageKind::kEssential},
    {StageId::kReport, "report", 1, 1'000, StageKind::kSkippable},
}};

#if defined(__aarch64__)
inline constexpr const StageTable& kTargetStageTable = kJetsonStageTable;
inline constexpr std::string_view kTargetName = "aarch64";
#elif defined(__arm__)
inline constexpr const StageTable& kTargetStageTable = kTk1StageTable;
inline constexpr std::string_view kTargetName = "armhf";
#else
inline constexpr const StageTable& kTargetStageTable = kX86StageTable;
inline constexpr std::string_view kTargetName = "x86-64";
#endif

constexpr bool table_in_order(const StageTable& table) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (index_of(table[i].id) != i) return false;
  }
  return true;
}

constexpr std::uint64_t total_budget_us(const StageTable& table) {
  std::uint64_t sum = 0;
  for (const StageSpec& spec : table) sum += spec.budget_us;
  return sum;
}

static_assert(table_in_order(kX86StageTable) && table_in_order(kJetsonStageTable) &&
                  table_in_order(kTk1StageTable),
              "stage tables list the stages in StageId order");
static_assert(total_budget_us(kX86StageTable) <= 100'000 &&
                  total_budget_us(kJetsonStageTable) <= 100'000 &&
                  total_budget_us(kTk1StageTable) <= 100'000,
              "the default budgets fit the default 100 ms cycle");

}  // namespace socnav::firmware
