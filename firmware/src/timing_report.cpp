#include "socnav/firmware/timing_report.hpp"

#include <cinttypes>

namespace socnav::firmware {
namespace {

double rate_hz(const Executive& e, const StageSpec& spec) {
  return 1e6 / (static_cast<double>(e.period_us()) * spec.rate_divisor);
}

// Share of all cycle time that the stage used.
double share_of_cycle(const Executive& e, const StageStats& s) {
  const double available =
      static_cast<double>(e.loop_stats().cycles) * static_cast<double>(e.period_us());
  return available > 0.0 ? static_cast<double>(s.total_us()) / available : 0.0;
}

const char* kind_name(StageKind kind) {
  switch (kind) {
    case StageKind::kEssential:
      return "essential";
    case StageKind::kSkippable:
      return "skippable";
    case StageKind::kAnytime:
      return "anytime";
  }
  return "?";
}

}  // namespace

void print_timing_report(const Executive& e, std::FILE* out, const PlannerReport* planner,
                         const GazeReport* gaze, const BaseIoReport* base) {
  const LoopStats& loop = e.loop_stats();
  const StageStats& c = loop.cycle;
  std::fprintf(out, "%s target=%.*s period_us=%u clock=monotonic\n", kTimingReportVersion,
               static_cast<int>(kTargetName.size()), kTargetName.data(), e.period_us());
  std::fprintf(out,
               "loop  cycles=%" PRIu64 " min=%" PRIu64 "us avg=%.1fus p99=%" PRIu64
               "us max=%" PRIu64 "us misses=%" PRIu64 " slips=%" PRIu64,
               loop.cycles, c.min_us(), c.mean_us(), c.p99_us(), c.max_us(), loop.deadline_misses,
               loop.slips);
  if (loop.start_jitter.count() > 0) {
    std::fprintf(out, " jitter_p99=%" PRIu64 "us jitter_max=%" PRIu64 "us",
                 loop.start_jitter.p99_us(), loop.start_jitter.max_us());
  } else {
    std::fputs(" jitter=n/a(virtual-time)", out);
  }
  std::fprintf(out, " heap_after_init=%" PRIu64 "\n", loop.heap_allocations_after_init);

  std::fprintf(out, "%-10s %7s %8s %7s %8s %7s %7s %8s %5s %5s %8s %6s %5s\n", "stage", "rate",
               "budget", "min", "avg", "p99", "max", "runs", "ovr", "skip", "cpu_avg", "share",
               "heap");
  for (const StageSpec& spec : e.table()) {
    const StageStats& s = e.stage_stats(spec.id);
    char rate[16];
    std::snprintf(rate, sizeof rate, "%.1fHz", rate_hz(e, spec));
    if (!e.attached(spec.id)) {
      std::fprintf(out, "%-10.*s %7s %8u %7s %8s %7s %7s %8s %5s %5s %8s %6s %5s  (not wired)\n",
                   static_cast<int>(spec.name.size()), spec.name.data(), rate, spec.budget_us, "-",
                   "-", "-", "-", "0", "-", "-", "-", "-", "-");
      continue;
    }
    std::fprintf(out,
                 "%-10.*s %7s %8u %7" PRIu64 " %8.1f %7" PRIu64 " %7" PRIu64 " %8" PRIu64
                 " %5" PRIu64 " %5" PRIu64 " %8.1f %5.2f%% %5" PRIu64 "\n",
                 static_cast<int>(spec.name.size()), spec.name.data(), rate, spec.budget_us,
                 s.min_us(), s.mean_us(), s.p99_us(), s.max_us(), s.count(), s.overruns(),
                 s.skips(), s.cpu_mean_us(), 100.0 * share_of_cycle(e, s), s.allocations());
  }

  if (planner != nullptr && planner->wired) {
    const PlannerReport& p = *planner;
    std::fprintf(out,
                 "planner decisions=%" PRIu64 " go=%" PRIu64 " wait=%" PRIu64 " avoid=%" PRIu64
                 " slow=%" PRIu64 " side_step=%" PRIu64 " give_way=%" PRIu64
                 " trials_mean=%.1f trials_min=%u trials_max=%u deadline_cut=%" PRIu64
                 " belief_particles=%u belief_redraws=%" PRIu64 " walker_guard_holds=%" PRIu64
                 " protective_stops=%" PRIu64 " passage_goes=%" PRIu64 "\n",
                 p.decisions(), p.go, p.wait, p.avoid, p.slow, p.side_step, p.give_way,
                 p.trials_mean(), p.trials_min, p.trials_max, p.deadline_cut, p.belief_particles,
                 p.belief_redraws, p.walker_guard_holds, p.protective_stops, p.passage_goes);
  }
  if (gaze != nullptr && gaze->wired) {
    const GazeReport& g = *gaze;
    std::fprintf(
        out,
        "gaze face_finder=\"%s\" people_finder=\"%s\" on=%s frames_judged=%" PRIu64
        " frames_superseded=%" PRIu64 " heads_seen=%" PRIu64 " heads_judged=%" PRIu64
        " slices_searched=%" PRIu64 " search_failures=%" PRIu64 " camera_only_people=%" PRIu64
        " people_without_depth=%" PRIu64 " people_over_capacity=%" PRIu64
        " heap_per_frame_max=%" PRIu64 " cpu_per_frame_max_ms=%.2f\n",
        g.face_finder, g.people_finder, g.on_worker_thread ? "worker-thread" : "loop-thread",
        g.frames_judged, g.frames_superseded, g.heads_seen, g.heads_judged, g.slices_searched,
        g.search_failures, g.camera_only_people, g.people_without_depth, g.people_over_capacity,
        g.heap_per_frame_max, g.cpu_per_frame_max_ms);
  }
  if (base != nullptr && base->reads.count > 0) {
    std::fprintf(out,
                 "base_driver reads=%" PRIu64 " read_avg=%.1fus read_max=%.1fus commands=%" PRIu64
                 " command_avg=%.1fus command_max=%.1fus\n",
                 base->reads.count, base->reads.mean_us(), base->reads.max_us(),
                 base->commands.count, base->commands.mean_us(), base->commands.max_us());
  }
  std::fputs("cycle/period", out);
  for (std::size_t b = 0; b < loop.cycle_share_bins.size(); ++b) {
    if (b < kCycleShareBinEdges.size()) {
      std::fprintf(out, " <%g%%:%" PRIu64, 100.0 * kCycleShareBinEdges[b],
                   loop.cycle_share_bins[b]);
    } else {
      std::fprintf(out, " >=100%%:%" PRIu64, loop.cycle_share_bins[b]);
    }
  }
  std::fputs("\nEND\n", out);
}

void write_timing_json(const Executive& e, JsonWriter& json, const PlannerReport* planner,
                       const GazeReport* gaze, const BaseIoReport* base) {
  const LoopStats& loop = e.loop_stats();
  json.begin_object("timing");
  json.value("version", kTimingReportVersion);
  json.value("target", kTargetName);
  json.value("period_us", e.period_us());
  json.value("cycles", loop.cycles);
  json.value("deadline_misses", loop.deadline_misses);
  json.value("deadline_misses_on_cpu", loop.deadline_misses_on_cpu);
  json.value("slips", loop.slips);
  json.value("heap_allocations", loop.heap_allocations_after_init);
  json.begin_object("cycle");
  json.value("min_us", loop.cycle.min_us());
  json.value("mean_us", loop.cycle.mean_us());
  json.value("p50_us", loop.cycle.p50_us());
  json.value("p99_us", loop.cycle.p99_us());
  json.value("max_us", loop.cycle.max_us());
  json.value("cpu_mean_us", loop.cycle.cpu_mean_us());
  json.end_object();
  if (loop.start_jitter.count() > 0) {
    json.value("jitter_p99_us", loop.start_jitter.p99_us());
    json.value("jitter_max_us", loop.start_jitter.max_us());
  } else {
    json.null("jitter_p99_us");
    json.null("jitter_max_us");
  }
  json.begin_array("cycle_share_histogram");
  for (std::size_t b = 0; b < loop.cycle_share_bins.size(); ++b) {
    json.begin_object();
    if (b < kCycleShareBinEdges.size()) {
      json.value("below_share", kCycleShareBinEdges[b]);
    } else {
      json.null("below_share");
    }
    json.value("cycles", loop.cycle_share_bins[b]);
    json.end_object();
  }
  json.end_array();
  json.begin_array("stages");
  for (const StageSpec& spec : e.table()) {
    const StageStats& s = e.stage_stats(spec.id);
    json.begin_object();
    json.value("name", spec.name);
    json.value("kind", kind_name(spec.kind));
    json.value("wired", e.attached(spec.id));
    json.value("rate_hz", rate_hz(e, spec));
    json.value("budget_us", spec.budget_us);
    json.value("count", s.count());
    json.value("min_us", s.min_us());
    json.value("mean_us", s.mean_us());
    json.value("p50_us", s.p50_us());
    json.value("p99_us", s.p99_us());
    json.value("max_us", s.max_us());
    json.value("overruns", s.overruns());
    json.value("skips", s.skips());
    json.value("cpu_mean_us", s.cpu_mean_us());
    json.value("share_of_cycle", share_of_cycle(e, s));
    json.value("heap_allocations", s.allocations());
    json.end_object();
  }
  json.end_array();
  if (planner != nullptr && planner->wired) {
    const PlannerReport& p = *planner;
    json.begin_object("planner");
    json.value("decisions", p.decisions());
    json.value("go", p.go);
    json.value("wait", p.wait);
    json.value("avoid", p.avoid);
    json.value("slow", p.slow);
    json.value("side_step", p.side_step);
    json.value("give_way", p.give_way);
    json.value("trials_mean", p.trials_mean());
    json.value("trials_min", p.trials_min);
    json.value("trials_max", p.trials_max);
    json.value("deadline_cut", p.deadline_cut);
    json.value("belief_particles", p.belief_particles);
    json.value("belief_redraws", p.belief_redraws);
    json.value("walker_guard_holds", p.walker_guard_holds);
    json.value("passage_goes", p.passage_goes);
    json.value("protective_stops", p.protective_stops);
    json.end_object();
  }
  if (gaze != nullptr && gaze->wired) {
    const GazeReport& g = *gaze;
    json.begin_object("gaze");
    json.value("face_finder", g.face_finder);
    json.value("on_worker_thread", g.on_worker_thread);
    json.value("frames_judged", g.frames_judged);
    json.value("frames_superseded", g.frames_superseded);
    json.value("heads_seen", g.heads_seen);
    json.value("heads_judged", g.heads_judged);
    json.value("people_finder", g.people_finder);
    json.value("slices_searched", g.slices_searched);
    json.value("search_failures", g.search_failures);
    json.value("camera_only_people", g.camera_only_people);
    json.value("people_without_depth", g.people_without_depth);
    json.value("people_over_capacity", g.people_over_capacity);
    json.value("heap_per_frame_max", g.heap_per_frame_max);
    json.value("cpu_per_frame_max_ms", g.cpu_per_frame_max_ms);
    json.end_object();
  }
  if (base != nullptr && base->reads.count > 0) {
    json.begin_object("base_driver");
    json.value("reads", base->reads.count);
    json.value("read_avg_us", base->reads.mean_us());
    json.value("read_max_us", base->reads.max_us());
    json.value("commands", base->commands.count);
    json.value("command_avg_us", base->commands.mean_us());
    json.value("command_max_us", base->commands.max_us());
    json.end_object();
  }
  json.end_object();
}

}  // namespace socnav::firmware
