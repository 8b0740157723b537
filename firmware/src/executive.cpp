#include "socnav/firmware/executive.hpp"

#include "socnav/hal/alloc_counter.hpp"

namespace socnav::firmware {
namespace {

std::uint64_t to_us(hal::TimeNs ns) {
  return ns > 0 ? static_cast<std::uint64_t>(ns / 1000) : 0;
}

}  // namespace

void Executive::configure(const StageTable& table, std::uint32_t period_us) {
  table_ = table;
  period_us_ = period_us;
  reset_stats();
}

void Executive::reset_stats() {
  for (StageStats& s : stage_stats_) s.clear();
  loop_ = LoopStats{};
}

bool Executive::run_cycle(hal::TimeNs world_now_ns, hal::TimeNs scheduled_start_ns) {
  const hal::alloc::Scope cycle_allocations;
  const hal::TimeNs period_ns = hal::us_to_ns(period_us_);
  const hal::TimeNs start_ns = clock_.now_ns();
  const hal::TimeNs cpu_start_ns = hal::thread_cpu_time_ns();
  if (scheduled_start_ns >= 0) {
    const hal::TimeNs late_ns = start_ns - scheduled_start_ns;
    const std::uint64_t jitter_us = to_us(late_ns < 0 ? -late_ns : late_ns);
    loop_.start_jitter.record(jitter_us, 0, false, 0);
    if (late_ns >= period_ns) ++loop_.slips;
  }

  CycleContext ctx;
  ctx.cycle = loop_.cycles;
  ctx.world_now_ns = world_now_ns;
  ctx.start_ns = start_ns;
  ctx.deadline_ns = start_ns + period_ns;
  ctx.timing_clock = &clock_;

  for (std::size_t i = 0; i < kStageCount; ++i) {
    const StageSpec& spec = table_[i];
    StageHook* hook = hooks_[i];
    if (hook == nullptr || loop_.cycles % spec.rate_divisor != 0) continue;
    const std::int64_t left_us = ctx.time_available_us();
    const bool no_room = (spec.kind == StageKind::kSkippable && left_us < spec.budget_us) ||
                         (spec.kind == StageKind::kAnytime && left_us <= 0);
    if (no_room) {
      stage_stats_[i].record_skip();
      continue;
    }
    const hal::alloc::Scope stage_allocations;
    const hal::TimeNs t0 = clock_.now_ns();
    const hal::TimeNs cpu0 = hal::thread_cpu_time_ns();
    hook->run(ctx);
    const hal::TimeNs cpu1 = hal::thread_cpu_time_ns();
    const hal::TimeNs t1 = clock_.now_ns();
    const std::uint64_t elapsed_us = to_us(t1 - t0);
    stage_stats_[i].record(elapsed_us, to_us(cpu1 - cpu0), elapsed_us > spec.budget_us,
                           stage_allocations.allocations());
  }

  const hal::TimeNs end_ns = clock_.now_ns();
  const hal::TimeNs elapsed_ns = end_ns - start_ns;
  const bool missed = elapsed_ns > period_ns;
  const hal::TimeNs cpu_ns = hal::thread_cpu_time_ns() - cpu_start_ns;
  loop_.cycle.record(to_us(elapsed_ns), to_us(cpu_ns), missed, cycle_allocations.allocations());
  if (missed && cpu_ns > period_ns) ++loop_.deadline_misses_on_cpu;
  loop_.heap_allocations_after_init += cycle_allocations.allocations();
  const double share = static_cast<double>(elapsed_ns) / static_cast<double>(period_ns);
  std::size_t bin = 0;
  while (bin < kCycleShareBinEdges.size() && share >= kCycleShareBinEdges[bin]) ++bin;
  ++loop_.cycle_share_bins[bin];
  ++loop_.cycles;
  if (missed) {
    ++loop_.deadline_misses;
    if (deadline_handler_ != nullptr) {
      deadline_handler_->on_deadline_miss(world_now_ns, (elapsed_ns - period_ns) / hal::kNsPerUs);
    }
  }
  return !missed;
}

}  // namespace socnav::firmware
