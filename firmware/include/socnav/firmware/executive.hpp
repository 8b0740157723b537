#pragma once
// The executive: runs the stage table once per cycle, times every stage with the real monotonic
// clock (and the thread CPU clock), counts overruns, skips, deadline misses and heap allocations,
// and tells the deadline handler (the supervisor) at once when a cycle misses its deadline.
#include <array>
#include <cstdint>

#include "socnav/firmware/latency_histogram.hpp"
#include "socnav/firmware/stage_hook.hpp"
#include "socnav/firmware/stage_stats.hpp"
#include "socnav/firmware/stage_table.hpp"
#include "socnav/hal/clock.hpp"

namespace socnav::firmware {

class DeadlineHandler {
 public:
  virtual ~DeadlineHandler() = default;
  virtual void on_deadline_miss(hal::TimeNs world_now_ns, std::int64_t overrun_us) = 0;
};

// Cycle durations as a share of the period, in these upper bounds (the last bin is >= 100 %).
inline constexpr std::array<double, 7> kCycleShareBinEdges = {0.01, 0.05, 0.10, 0.25,
                                                              0.50, 0.75, 1.00};

struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t deadline_misses = 0;
  // Of those, the cycles whose own CPU time was over the period too: the others were held off
  // the CPU by other work on the machine.
  std::uint64_t deadline_misses_on_cpu = 0;
  std::uint64_t slips = 0;  // cycles that started a whole period or more late (real-time pacing)
  StageStats cycle;         // whole-cycle duration
  StageStats start_jitter;  // |actual - scheduled start|, real-time pacing only
  std::uint64_t heap_allocations_after_init = 0;  // in cycles, stages and between them
  std::array<std::uint64_t, kCycleShareBinEdges.size() + 1> cycle_share_bins{};
};

class Executive {
 public:
  explicit Executive(const hal::Clock& timing_clock) : clock_(timing_clock) {}
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  // Sets the table and period and clears the statistics.
  void configure(const StageTable& table, std::uint32_t period_us);

  void attach(StageId id, StageHook& hook) { hooks_[index_of(id)] = &hook; }
  void set_deadline_handler(DeadlineHandler& handler) { deadline_handler_ = &handler; }

  // Runs one cycle. `scheduled_start_ns` (timing clock) is when the pacer meant it to start;
  // pass a negative value when there is no real-time schedule (simulation), and no jitter is
  // recorded. Returns true when the cycle met its deadline.
  bool run_cycle(hal::TimeNs world_now_ns, hal::TimeNs scheduled_start_ns = -1);

  void reset_stats();
  const StageTable& table() const { return table_; }
  std::uint32_t period_us() const { return period_us_; }
  const StageStats& stage_stats(StageId id) const { return stage_stats_[index_of(id)]; }
  bool attached(StageId id) const { return hooks_[index_of(id)] != nullptr; }
  const LoopStats& loop_stats() const { return loop_; }

 private:
  const hal::Clock& clock_;
  StageTable table_ = kTargetStageTable;
  std::uint32_t period_us_ = 100'000;
  std::array<StageHook*, kStageCount> hooks_{};
  std::array<StageStats, kStageCount> stage_stats_{};
  DeadlineHandler* deadline_handler_ = nullptr;
  LoopStats loop_;
};

}  // namespace socnav::firmware
